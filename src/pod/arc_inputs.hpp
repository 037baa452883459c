#pragma once
// The observation files of a network POD arc (issue 10: "three consecutive days of RINEX for
// the 30 h arc, 3+24+3 h"). Any mix of files is given (folders of several days, one file per
// station and day, or one file spanning the whole arc, as `michi simulate --span 30h` writes);
// each file's time span is taken from its header, not from the folder it is in:
//   start: TIME OF FIRST OBS;
//   end:   TIME OF LAST OBS when present, else the start plus the file period of an IGS long
//          name (SSSSMRCCC_S_YYYYDDDHHMM_PPU_..., PPU = 01D, 30H, 15M), else plus 24 h (the
//          RINEX 2 short names are daily files).
// Per station (the 4-character name of the file), the files overlapping the arc are kept in time
// order; of two files that overlap each other the larger is kept (a full day before a cut-down
// window of the same day) and the other reported. A station's files are then read as one
// (mergeObservations).
//
// The arc of day D with arc_h hours is D 00:00 - (arc_h - 24)/2 h .. D+1 00:00 + (arc_h - 24)/2 h
// (30 h: D-1 21:00 .. D+1 03:00). Where no file of the network reaches one of its ends (the
// neighbour day's RINEX is missing), that end is moved to what the files cover, never inside
// day D, and said in the warnings.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/rinex_obs.hpp"
#include "time/epoch.hpp"
#include "time/time_scales.hpp"

namespace michi::pod {

struct ObservationSpan {
  std::filesystem::path file;
  std::string station;            // 4 characters, upper case
  time::Epoch start, end;         // GPST
  std::uintmax_t bytes = 0;
};

// The span of one RINEX observation file from its header (see above). Throws InputError
// (file, line) when the header has no TIME OF FIRST OBS.
ObservationSpan observationSpan(const std::filesystem::path& file, const time::TimeScales& scales);

struct ArcSelection {
  time::Epoch dayStart;           // D 00:00 GPST
  time::Epoch start, end;         // the arc (end excluded), on the interval grid
  double requested_h = 24.0;
  std::map<std::string, std::vector<std::filesystem::path>> stations;  // files in time order
  std::vector<std::string> warnings;  // files left out, missing neighbour days, shorter arc
  double hours() const { return (end - start) / 3600.0; }
};

// The files of each station for the arc of day dayStart (see above); interval_s: the arc ends
// are whole multiples of it from 00:00.
ArcSelection selectArcFiles(const std::vector<std::filesystem::path>& files,
                            const time::Epoch& dayStart, double arc_h, double interval_s,
                            const time::TimeScales& scales);

// One station's files read as one: the epochs of the later files appended to the first file's
// (epochs not after the last one are dropped), their values mapped onto the first file's
// observation types (types it does not have are dropped and counted in skippedCounts).
io::RinexObsData mergeObservations(std::vector<io::RinexObsData> parts);

// Drops the epochs, slip records and events outside [from, to) (unset: open), so that the
// preprocessing sees only the processing window: an arc then starts and ends inside it (its
// length is what the solution has), and a window's wide-lane mean never uses later data (the
// PPP-AR time to first fix). Returns the number of epochs dropped.
std::size_t clipToWindow(io::RinexObsData& data, const std::optional<time::Epoch>& from,
                         const std::optional<time::Epoch>& to);

}  // namespace michi::pod
