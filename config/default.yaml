# michi default configuration: every key michi knows, with its default value.
# A user file (--config FILE) may set any of these keys and nothing else; each key is documented
# in docs/configuration.md. Paths are relative to the data folder (--data DIR, $MICHI_DATA, or
# ../shared/data beside the repository) unless absolute.

data:
  # IERS/tzdata leap-second table (TAI-UTC since 1972, with its expiry date).
  leap_seconds: eop/leap-seconds.list
  # Earth orientation parameters: IERS finals2000A / finals.all, EOP 14 C04 (text),
  # EOP 20 C04 (CSV) or IGS ERP v2; the format is detected from the file.
  eop: eop/finals.all.iau2000.txt
  # JPL DE binary ephemeris (DE405/421/430/440 layouts, either byte order).
  ephemeris: jpl_ephem/de405_2014-12_2027-01/lnxp2015.405
  # Folder with the IERS Conventions 2010 tables (sub-daily EOP, nutation, tides).
  iers2010_tables: iers2010_tables
  # Static gravity field, ICGEM .gfc (EGM2008, tide-free).
  gravity_field: gravity/EGM2008_120.gfc
  # Ocean tide Stokes coefficients (FES2004, IERS 2010 eq. 6.15).
  ocean_tides: tides/fes2004_Cnm-Snm.dat
  # GPS box-wing surfaces and optical properties (IGS metadata style, per block).
  gps_box_wing: satmeta/ginan_boxwing_gps.yaml
  # Satellite catalogue (PRN <-> SVN <-> block <-> mass <-> dates), relative to the repository.
  satellite_catalogue: models/satellites.yaml

# The dynamic model of every satellite (michi fit and the network POD), paper Table 5.
dynamics:
  # Degree and order of the static gravity field (paper: 12).
  gravity_degree: 12
  tides:
    enabled: true
    solid_earth: true                      # IERS 2010 6.2, step 1
    solid_earth_frequency_dependent: true  # IERS 2010 6.2, step 2 (Tables 6.5a-c)
    solid_earth_pole: true                 # IERS 2010 eq. 6.22
    ocean_pole: true                       # IERS 2010 eq. 6.23
    ocean: true                            # FES2004 (data.ocean_tides)
    ocean_degree: 12                       # capped by gravity_degree
  third_bodies:
    sun: true
    moon: true
    venus: true
    jupiter: true
  # IERS 2010 eq. 10.12: Schwarzschild, Lense-Thirring, de Sitter.
  relativity: true
  # Radiation-pressure model: ecom2, ecom2d4, ecom5, ecom9, cannonball, boxwing, apriori, or a
  # sum such as boxwing+ecom5 / apriori+ecom5 (apriori: GPS box-wing; QZS-1, QZS-2/4: PCGT SRP +
  # TRP of the seed paper, models/qzss).
  srp: ecom2
  # Folder of the cached PCGT tables of the QZSS a priori SRP ("": $XDG_CACHE_HOME/michi/pcgt,
  # else ~/.cache/michi/pcgt). Tables are rebuilt when the model files change (hash).
  pcgt_cache_dir: ""
  # Force-model parameters estimated on top of the models' defaults (ECOM, empirical
  # accelerations): glob patterns of their names, e.g. ["PCGT.*.rho", "PCGT.*.delta"] (the QZSS
  # a priori PCGT optics); michi fit --estimate. Constrain them with fit.parameter_sigmas.
  estimate: []
  # Calibrated a priori values of the adjustable SRP models (michi calibrate output, relative to
  # the repository or absolute), one file per IGS block: they replace the as-built values of the
  # parameters they list (PCGT.area.*, PCGT.<material>.rho|delta, QZSS-TRP.scale) for every
  # satellite of their block when its srp model has an "apriori" part. [] = the as-built model.
  srp_calibrations: []
  # Piecewise-constant empirical accelerations R/A/C, interval in hours (0: none).
  empirical_interval_h: 0
  # One estimated constant radial acceleration per satellite and arc ("CONST.R.0", m/s^2, a
  # priori 0, free unless fit.parameter_sigmas constrains it): what the a priori radial models
  # (antenna thrust, Earth radiation) leave (docs/gps-force-model.md). michi fit --const-radial.
  constant_radial: false
  # Antenna thrust (transmit power per block, model-reference 4.10).
  antenna_thrust: true
  # Earth albedo and infrared pressure (Knocke, model-reference 4.9) on the block's box-wing model
  # (GPS) or on the plates of its geometry model (QZSS: models/qzss/*.yaml, faces summed per
  # face group and material, solar array turned to the Sun).
  earth_radiation: true
  # The surfaces it acts on: boxwing (every face of the block's box-wing, solar panels and the
  # faces' thermal re-emission included; Rodriguez-Solano et al. 2012) or earth_facing_plate
  # (the +Z bus face alone, Cr = 1 + rho + 2/3 delta: michi before issue 12).
  earth_radiation_surfaces: boxwing

# michi fit: the dynamic model fitted to precise orbits (SP3).
fit:
  # Arc length in hours: 24 (one day) or 30 (3 + 24 + 3 h across the day boundaries).
  arc_h: 24
  max_iterations: 10
  # A priori standard deviation of an SP3 coordinate (m).
  sigma_m: 0.01
  # Outlier screening from the second iteration: reject |residual| > factor x 3D RMS ...
  outlier_factor: 5.0
  # ... but never below this (m).
  outlier_floor_m: 0.05
  # Fewer precise positions in the arc than this: the satellite is skipped.
  min_samples: 24
  # A priori constraints of estimated force-model parameters, "PATTERN=SIGMA" (glob pattern of
  # the name; SIGMA in the parameter's SI unit: m/s^2 for ECOM, 1 for PCGT optics): a
  # pseudo-observation parameter = a priori value. First match wins. michi fit --constrain.
  # E.g. the seed paper's GPS ECOM9 ["ECOM.*=3e-10"], QZSS optics ["PCGT.*=0.1"].
  parameter_sigmas: []
  # Estimate corrections to the a priori pole, its rates and LOD, common to every satellite of an
  # arc, with the orbits (michi fit --estimate-eop): the SP3's own Earth orientation. An
  # analysis centre's orbits are in the ITRF of its own EOP, 0.05-0.2 mas from the IERS series.
  estimate_eop: false
  # Integrator (CVODE Adams) relative tolerance.
  rtol: 5.0e-15

# michi calibrate: the adjustable SRP parameters of one IGS block from many days at once
# (Ceres, bounded; docs/qzss-calibration.md).
calibrate:
  # The a priori model whose parameters are calibrated, with the day-local ECOM on top.
  srp: apriori+ecom5
  # The shared (calibrated) parameters: glob patterns of their names. The +-Y faces (lit only
  # at the noon/midnight turns in yaw steering) and the optics (degenerate with the area scales)
  # are left out by default (docs/qzss-calibration.md).
  parameters: ["PCGT.area.px", "PCGT.area.mx", "PCGT.area.pz", "PCGT.area.mz", "PCGT.area.array", "QZSS-TRP.scale"]
  # Bounds "PATTERN=LOWER:UPPER", first match wins; after them the physical defaults: area
  # scales and QZSS-TRP.scale in [0.5, 1.5], optical coefficients in [0, 1] (rho + delta <= 1
  # by a penalty).
  bounds: []
  # Standard deviation of each day's ECOM parameters about their a priori (m/s^2): tight, so
  # that the calibrated model carries the signal (the seed paper: |ECOM5| < 2 nm/s^2).
  ecom_sigma: 1.0e-9
  # A day whose cost exceeds factor^2 x the median day's start cost is down-weighted (Huber).
  huber_factor: 3.0
  # A day whose a priori fit (ECOM on the as-built model) is worse than this 3D RMS (m) is
  # dropped as diverging.
  max_start_rms_m: 0.5
  max_iterations: 25

# michi ppp: precise point positioning of one station on fixed precise orbits and clocks.
ppp:
  # static (one position per run) or kinematic (a position per epoch).
  mode: static
  # Processing interval (s): observations are decimated to it (30 possible).
  interval_s: 300.0
  # Elevation mask (degrees).
  elevation_mask_deg: 10.0
  # A priori IF code / phase standard deviation at zenith (m); sigma(e) = sigma / sin(e).
  code_sigma_m: 0.3
  phase_sigma_m: 0.003
  # Elevation weighting: sin2 (sigma/sin e) or rtklib (sigma^2 (1 + 1/sin^2 e)/2).
  weighting: sin2
  # Zenith wet delay piece length / node spacing, hours.
  ztd_interval_h: 2.0
  # ZWD model: constant (one value per interval) or linear (continuous, nodes every interval).
  ztd_model: linear
  # Piecewise-constant N/E troposphere gradients, interval in hours, a priori sigma (m).
  gradient_interval_h: 24.0
  gradient_sigma_m: 0.01
  # Gauss-Newton iterations at most (then the screening rounds).
  max_iterations: 8
  # Screening: reject the worst residual per epoch above this many normalised RMS.
  outlier_factor: 4.0
  # Systems used (letters: G GPS, J QZSS).
  systems: GJ
  # Preprocessing: a gap longer than this (s) starts a new ambiguity arc; shorter arcs than
  # min_arc_epochs (at the processing interval) are dropped.
  max_gap_s: 600.0
  min_arc_epochs: 5
  # Phase ambiguities: float, or fixed (PPP-AR: needs satellite OSBs, michi ppp --bia; wide-lane
  # from Melbourne-Wuebbena, narrow-lane by LAMBDA on between-satellite differences; docs/cli.md).
  ambiguities: float
  # Arcs shorter than this (s) stay float.
  ar_min_arc_s: 600.0
  # Wide-lane: fixed where |MW mean - receiver bias - integer| <= this (cycles) and the sigma of
  # the arc's MW mean <= ar_wl_max_sigma_cycles.
  ar_wl_max_fraction: 0.25
  ar_wl_max_sigma_cycles: 0.15
  # Narrow-lane validation: LAMBDA ratio and bootstrapped success rate of the fixed subset
  # (partial fixing drops the least precise until both pass).
  ar_ratio: 3.0
  ar_success_rate: 0.999
  # No narrow-lane of a system is fixed where the robust scatter of its float between-satellite
  # fractions exceeds this (cycles): the products' satellite model or clocks differ from
  # michi's. Only floats of sigma <= half this value count (at least 3, else no guard).
  ar_nl_max_scatter_cycles: 0.2
  # Sigma (m) of the fixed integers as conditions in the normal equations.
  ar_constraint_sigma_m: 0.0001
  # Time to first fix: the solution of growing windows of this step (s) until one has
  # ar_ttff_min_fixed narrow-lane fixes; 0: not computed.
  ar_ttff_step_s: 300.0
  ar_ttff_min_fixed: 4

# michi pod: the network POD (orbits, clocks, stations, troposphere from undifferenced IF code
# and phase of a station network; paper Table 5). The station model (troposphere pieces,
# gradients, weighting, screening factor, preprocessing gaps) follows the ppp section.
pod:
  # Arc length in hours: 24 (the day) or 30 = 3 + 24 + 3 h (the neighbour days' RINEX; products stay 24 h).
  arc_h: 24
  # Satellites whose phase observations (all stations) span fewer hours of the arc are left out.
  min_satellite_hours: 6.0
  # Processing interval (s): the network epochs of the clocks and the products.
  interval_s: 300.0
  # Elevation mask (degrees). 7 as at most IGS analysis centres: the low passes add geometry
  # (the real 2016-044 network of 20 stations: 23.4 cm at 10 degrees, 19.8 cm at 7; docs/pod.md).
  elevation_mask_deg: 7.0
  # A priori IF code / phase standard deviation at zenith (m); sigma(e) = sigma / sin(e).
  code_sigma_m: 0.3
  phase_sigma_m: 0.003
  # Systems used (G GPS, J QZSS).
  systems: GJ
  # Radiation-pressure model of GPS and of QZSS satellites (dynamics.srp names, e.g. ecom2,
  # ecom9, apriori+ecom5).
  srp_gps: ecom2
  srp_qzss: ecom2
  # A priori constraints of estimated force-model parameters, "[SATS:]PATTERN=SIGMA" (as
  # fit.parameter_sigmas; SATS a glob of PRNs), about the values force_apriori names. Default:
  # QZSS free (the paper's "seven ECOM parameters without a priori model"), the periodic ECOM2
  # terms of GPS at the paper's 0.3 nm/s^2 (2016-044 real network: GPS 22.9 cm against ESA,
  # 34.2 cm free).
  parameter_sigmas: ["J*:ECOM2.*=0", "ECOM2.D2*=3e-10", "ECOM2.B1*=3e-10", "ECOM2.D4*=3e-10"]
  # What the constraints pull to: model (the force model's a priori values, 0 for ECOM terms)
  # or fit (the values fitted to the a priori orbit: only for a precise a priori such as the
  # previous day's product; a broadcast or perturbed a priori distorts them).
  force_apriori: model
  # A long arc (docs/pod.md): the dynamics start long_arc_h hours (0: none, at most 36) before
  # the arc, where the a priori SP3's positions (a previous day's product) are observations of
  # the orbit with sigma long_arc_sigma_m per coordinate (m), as CODE's multi-day arcs carry the
  # days before.
  long_arc_h: 0.0
  long_arc_sigma_m: 0.02
  # Estimate corrections to the a priori pole, pole rates and LOD (paper Table 5 "EOPs";
  # UT1-UTC and the nutation stay a priori: the orbits take them up). Products: the SP3 in the
  # ITRF of the estimated EOP and the IGS ERP file.
  estimate_eop: true
  # The pole held continuous with the previous day's solution (michi pod --previous DIR with
  # its pod.json; a campaign gives it) at the day's 00:00: sigma in mas per component (0: off).
  # Both days must use the same a priori EOP series.
  eop_continuity_sigma_mas: 0.0
  # Station datum over the stations with SINEX coordinates: nnr (no-net-rotation; the origin
  # from the orbit dynamics), nnt+nnr (minimum constraints, as IGS analysis centres), or
  # fiducial (constrained to their SINEX values). The origin from the dynamics of a sparse
  # network is weak: 13 simulated stations are 5-12 cm off with nnr, 0.5-3.3 cm with nnt+nnr.
  datum: nnt+nnr
  # Sigma of the NNT/NNR conditions, or of each fiducial coordinate (m).
  datum_sigma_m: 0.001
  # Sigma of the other a priori coordinates (m): loose.
  loose_sigma_m: 10.0
  # Stations the SINEX lacks: spp (a priori = their single point position over the arc, with
  # --navigation files, else those of --apriori, else the a priori SP3 orbits and clocks; the
  # "spp" section's options at the POD's interval), header (the RINEX APPROX POSITION XYZ) or
  # leave_out (reported and left out). Never fiducial: loose_sigma_m.
  stations_not_in_sinex: spp
  # Iterations end when the largest orbit and station corrections are below this (m).
  convergence_m: 0.002
  max_iterations: 6
  # Screening rounds after convergence (PPP's per-epoch rule per station).
  max_screening_rounds: 4
  # A screening round that rejects at most this fraction of the observations (and splits no arc)
  # is the last: solved once more without them, then no further round. 0: until none is rejected.
  screening_last_fraction: 1.0e-4
  # Worker threads (stations, satellites).
  threads: 2
  # Phase ambiguities: float, or fixed (integer ambiguity resolution after the float solution:
  # wide-lane from Melbourne-Wuebbena, narrow-lane by LAMBDA per station on between-satellite
  # differences, with satellite fractional-cycle biases from the network; docs/pod.md).
  ambiguities: float
  # Arcs shorter than this (s) stay float.
  ar_min_arc_s: 1800.0
  # Wide-lane: fixed where |MW mean - biases - integer| <= this (cycles) and the sigma of the
  # arc's MW mean <= ar_wl_max_sigma_cycles (0.15: rounding success 2 Phi(1/(2 sigma)) - 1 >= 0.999).
  ar_wl_max_fraction: 0.25
  ar_wl_max_sigma_cycles: 0.15
  # Narrow-lane validation: LAMBDA ratio (second best / best squared norm) and bootstrapped
  # success rate of the fixed subset (partial fixing drops the least precise until both pass).
  ar_ratio: 3.0
  ar_success_rate: 0.999
  # Narrow-lane: nothing is fixed when the robust scatter (1.4826 MAD) of the bias-corrected
  # float narrow-lane ambiguities about their integers exceeds this (cycles): the float solution
  # cannot tell the integers apart.
  ar_nl_max_scatter_cycles: 0.2
  # Resolution rounds: each after the first runs on the fixed solution of the round before
  # (better orbits tell more integers apart) and is kept where it fixes more narrow-lanes; each
  # costs one more network solution; a round that adds fewer than 2 % of the arcs is the last.
  # (50 simulated stations, 5 min: narrow-lane fixed 935 / 1553 / 1976 / 2030 of 2701 arcs in
  # rounds 1-4, none wrong; GPS orbits 3.31 -> 1.89 cm.)
  ar_rounds: 4
  # The scatter that calibrates the station covariances of the narrow-lane search: network
  # (one figure, the robust scatter of all searched floats) or time_satellite (per arc: the
  # scatter of the arcs whose midpoint is in the same 2 h, times its satellite's over the
  # network's; the ends of a 30 h arc and a poor satellite scatter 2-3 x more than the middle).
  ar_scatter_calibration: network
  # Rounds after the first only where the first round's float scatter (as for
  # ar_nl_max_scatter_cycles) of the arcs whose midpoint is in the middle 24 h of the arc (all
  # of them for a 24 h arc) is at most this: they build on its integers (40 simulated stations
  # at 10 min, scatter 0.155: wrong fixes 2 -> 24 -> 50 in 4 rounds; 50 stations at 5 min,
  # 0.106-0.12, and 133 stations at 30 s, 0.097: none or 0.3 %).
  ar_rounds_max_scatter_cycles: 0.13
  # Sigma (m) of the fixed integers as conditions in the normal equations.
  ar_constraint_sigma_m: 0.0001
  # Simulation truth (michi simulate's truth/ambiguities.json) to count wrong fixes in
  # pod.json; "" none.
  ar_truth: ""
  # Default inputs (relative to the data folder; michi pod --atx/--stations/--blq override):
  # antenna files searched in order, station coordinates (SINEX; "" none), ocean loading (BLQ).
  antennas: [antex/sidereon_igs20_gps_sats_plus_TRM59800_LEIAR20.atx, antex/orekit_igs20-small.atx, antex/orekit_igs14-small.atx, antex/ngs_abs.pcv]
  stations: sinex/igs20P2131_wocov.snx
  ocean_loading: tides/OLOAD_GO.BLQ
  # IGS long product names CCC0PPPTTT_YYYYDDD0000_01D_05M_ORB.SP3: centre, project, solution.
  centre: MIC
  project: OPS
  solution: FIN
  # Save each step's result under OUT/steps with a key of its inputs (files, configuration
  # sections, binary), so that a rerun skips the steps whose inputs did not change (a priori
  # orbits, solution); false: always compute, nothing saved.
  step_cache: true

# michi spp: single point positioning from code and broadcast ephemerides (a priori for the POD).
spp:
  # Processing interval (s): epochs at multiples of it in the day (0: every epoch).
  interval_s: 30.0
  # Elevation mask (degrees).
  elevation_mask_deg: 10.0
  # Systems used (G GPS, J QZSS; a GPS-QZSS clock offset is estimated when both are present).
  systems: GJ
  # auto (IF code where both codes, else L1 + Klobuchar), if (IF only) or klobuchar (L1 only).
  ionosphere: auto
  # A priori code sigma at zenith (m): IF code incl. broadcast orbit/clock; L1 + Klobuchar.
  code_sigma_m: 1.0
  single_frequency_sigma_m: 3.0
  # Elevation weighting: sin2 (sigma/sin e) or rtklib (sigma^2 (1 + 1/sin^2 e)/2).
  weighting: sin2
  # Relative humidity of the a priori zenith wet delay (Saastamoinen, GPT temperature).
  relative_humidity: 0.7
  # Least-squares iterations at most; converged when the position changes by less (m).
  max_iterations: 10
  convergence_m: 1.0e-4
  # Screening: exclude the largest normalised residual (w-test) above this and re-solve,
  # never below min_satellites satellites.
  outlier_threshold: 4.0
  min_satellites: 5
  # Epochs with a larger PDOP are rejected.
  max_pdop: 30.0
  # Static estimate: epochs beyond this many robust (MAD) sigmas from the median are left out.
  static_outlier_factor: 5.0

slr:
  # SLR residuals of an orbit against normal points (michi slr).
  # Normal points below this elevation (degrees) are not used.
  elevation_mask_deg: 10.0
  # Residuals above this (m, after the pass fit) are rejected (the paper's 0.5 m), then
  # iteratively those beyond sigma_clip standard deviations about each target's mean.
  max_residual_m: 0.5
  sigma_clip: 3.0
  # Per pass: none (orbit validation), bias, or bias+time (range and time bias: predictions).
  pass_fit: none
  # Corrections (switch off to see their size).
  troposphere: true
  tides: true
  relativity: true
  # Laser wavelength when the CRD C0 record has none (nm).
  default_wavelength_nm: 532.0

orbit_comparison:
  # Comparison of two orbit products, A - B in radial/along/cross of A (michi compare).
  # 0: at the epochs common to both products; > 0: every step_s seconds over the common window,
  # both interpolated (Lagrange, never across a gap or a dropped manoeuvre sample) (--step).
  step_s: 0.0
  # Lagrange polynomial order of the interpolation (points = order + 1), also for the velocity
  # of A that defines the RAC frame.
  interpolation_order: 10
  # Estimate a 7-parameter Helmert transformation (T, R, D) from the satellites kept and remove
  # it before the statistics (the IGS practice for comparing centres) (--helmert).
  helmert: false
  # Systems whose satellites the Helmert is estimated from; it is applied to every satellite.
  # Empty or none of them compared: all satellites kept.
  helmert_systems: G
  # A satellite whose 3D RMS exceeds outlier_factor times the median of its system is reported
  # but flagged and left out of the summaries and the Helmert estimate (0: no such rule).
  outlier_factor: 5.0
  # Satellites with fewer common epochs are flagged likewise.
  min_epochs: 10
  # SP3 system letters compared (G GPS, J QZSS, E, R, C ...) (--systems).
  systems: GJ
  # Velocity of the RAC frame: inertial (v_ITRS + omega x r, correct) or earth_fixed (SP3 as it
  # is: wrong for the QZSS IGSO/GEO; only to show the size of that error).
  rac_velocity: inertial

clock_fit:
  # Clock linear-fit report (michi clocks): per satellite and day, a + b t fitted by least
  # squares, RMS of the residuals after iterative sigma clipping, and the Allan deviation.
  # Residuals beyond this many RMS are excluded, iteratively.
  sigma_clip: 3.0
  # A gap longer than this (s; at least twice the sampling interval) splits the day.
  max_gap_s: 900.0
  # Segments with fewer samples are not fitted (at least 3).
  min_samples: 10
  # Jump test on the first differences: beyond jump_sigma robust (MAD) standard deviations
  # and at least min_jump_ns of phase step, a jump splits the day.
  jump_sigma: 10.0
  min_jump_ns: 1.0
  # Remove the epoch-wise mean of all satellites' residuals (the reference clock's own noise).
  remove_ensemble_mean: false
  # Systems (letters) and satellites (empty: all of the systems) reported.
  systems: GJ
  satellites: []
  # Averaging times (s) of the overlapping Allan deviation (rounded to the sampling interval).
  adev_taus_s: [30, 300, 900, 3600, 10000]

earth_orientation:
  # How the CIP coordinates X, Y are evaluated (both IAU 2006/2000A, ERFA): "angles" from the
  # precession-nutation matrix as ERFA's eraC2t06a (agrees with the equinox-based transformation
  # to 1e-15 rad), or "series" from the X, Y developments eraXy06 (IERS 2010 eq. 5.16, Tables
  # 5.2a/b; differs from "angles" by up to 2.4 micro-arcseconds, 0.3 mm at GNSS altitude).
  cip_xy: angles
  # Lagrange interpolation points of the daily EOP series (even, 2..8).
  interpolation_points: 4
  # IERS 2010 ch. 8 diurnal/semi-diurnal ocean-tide variations of x_p, y_p, UT1
  # (Tables 8.2ab, 8.3ab), added to the interpolated series.
  subdaily_ocean_tides: true
  # IERS 2010 ch. 5.5.1 libration terms of polar motion (Table 5.1a) and UT1 (Table 5.1b).
  subdaily_libration: true

# michi simulate: network observations from real SP3 orbits and clocks (truth), RINEX 3.04.
simulate:
  # Observation span (hours, from 00:00 of --day) and interval (s).
  span_h: 24.0
  interval_s: 30.0
  # Seed of every random process (the same seed gives byte-identical files).
  seed: 1
  # Elevation mask of the simulated observations (degrees).
  elevation_mask_deg: 5.0
  # White noise per carrier at zenith (m); sigma(e) = sigma / sin(e).
  code_sigma_m: 0.3
  phase_sigma_m: 0.003
  # Zenith wet delay random walk (mm per sqrt(hour)).
  zwd_random_walk_mm_per_sqrt_h: 5.0
  # Peak of the single-layer VTEC model (TECU, 14 h local time at the equator).
  vtec_peak_tecu: 20.0
  # Receiver clock random walk (s per sqrt(s)).
  receiver_clock_random_walk_s_per_sqrt_s: 1.0e-10
  # Injected events per station: cycle slips, share of code outliers, 1 ms clock jumps,
  # receiver outages of gap_length_s. 0: a clean day.
  slips_per_station: 0
  outlier_rate: 0.0
  clock_jumps_per_station: 0
  gaps_per_station: 0
  gap_length_s: 600.0
  # RINEX APPROX POSITION XYZ = truth + white noise of this sigma per axis (m).
  approx_position_sigma_m: 0.5
  # Systems simulated (G GPS, J QZSS).
  systems: GJ
  # gzip the RINEX observation files (.rnx.gz).
  gzip: false
  # Stations simulated in parallel.
  threads: 2
  # RUN BY of the files and the analysis-centre code of the truth clocks / a priori SP3.
  centre: SIM
  # Ocean loading (BLQ, searched in order) and antenna files (ANTEX/NGS, searched in order).
  blq: [tides/OLOAD_GO.BLQ, tides/oceanload_pride_FES2004.blq]
  antennas: [antex/sidereon_igs20_gps_sats_plus_TRM59800_LEIAR20.atx, antex/orekit_igs20-small.atx, antex/ngs_abs.pcv]
  # SIMULATED SLR normal points (michi simulate --slr-out, CRD v2.01): the ILRS stations (the
  # paper's seven), one normal point per bin of slr_interval_s, white one-way range noise
  # slr_noise_m, elevation mask, passes split into sessions of at most slr_max_session_s.
  slr_stations: [BEIL, CHAL, JFNL, KUN2, SHA2, STL3, YARL]
  slr_interval_s: 300.0
  slr_noise_m: 0.005
  slr_elevation_mask_deg: 20.0
  slr_max_session_s: 3600.0
