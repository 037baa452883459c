// michi pod killed and run again (issue 10: acceptance 5, "no half-written product after a kill
// (-9) in the middle"; "each output saved so that a rerun starts from the first step whose
// inputs changed"). A small simulated network (truth = ESA 2016-044, 5 IGS stations, 24 h at
// 5 min, processed at 10 min, 20 GPS satellites: seconds per run):
//  - SIGKILL at a few moments (the iterations, the products step, after the products):
//    products/ then holds
//    the complete set of an earlier run or none, never a partial file; what the killed run
//    left under a temporary name is removed by the next run, which completes;
//  - a rerun with the same inputs restores the saved steps (pod.json steps[].cached) and writes
//    byte-identical products; a changed configuration key of the solution recomputes it (the
//    a priori orbits stay restored); one more station file recomputes the solution too.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_michi.hpp"
#include "support/test_data.hpp"

namespace {

namespace fs = std::filesystem;
constexpr const char* kPrev = "sp3/esa_2016_043-044/esa18835.sp3";
constexpr const char* kDay = "sp3/esa_2016_043-044/esa18836.sp3";
constexpr const char* kSinex = "sinex/igs20P2131_wocov.snx";
constexpr const char* kSp3 = "MIC0OPSFIN_20160440000_01D_10M_ORB.SP3";
constexpr const char* kProducts[] = {kSp3, "MIC0OPSFIN_20160440000_01D_10M_CLK.CLK", "MIC0OPSFIN_20160440000_01D_01D_SOL.SNX",
                                     "MIC0OPSFIN_20160440000_01D_01D_ERP.ERP"};

std::string data(const char* rel) { return michi::test::dataFile(rel).string(); }

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// Runs `michi ARGS` and sends it SIGKILL as soon as a line of its output contains `trigger`.
// Returns true if it was killed (false: it ended before the line came).
bool runAndKillAt(const std::string& args, const std::string& trigger) {
  int fd[2];
  if (pipe(fd) != 0) return false;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fd[1], 1);
    dup2(fd[1], 2);
    close(fd[0]);
    const std::string cmd = std::string("exec ") + MICHI_EXE + " --data " + michi::test::dataDir().string() + " " + args;
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fd[1]);
  FILE* out = fdopen(fd[0], "r");
  char line[4096];
  bool killed = false;
  while (std::fgets(line, sizeof line, out))
    if (!killed && std::string(line).find(trigger) != std::string::npos) {
      kill(pid, SIGKILL);
      killed = true;
    }
  fclose(out);
  int status = 0;
  waitpid(pid, &status, 0);
  return killed && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

// Files under dir with a temporary name (core/atomic_file, pod/step_cache StagedFolder).
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) v.push_back(e.path().string());
  return v;
}

class PodRestart : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!fs::exists(michi::test::dataFile(kPrev)) || !fs::exists(michi::test::dataFile(kSinex))) return;
    dir_ = new fs::path(michi::test::tempDir("cli_pod_restart"));
    const auto sim = michi::test::runMichi("simulate --truth-sp3 " + data(kPrev) + " " + data(kDay) + " --stations " +
                                           data(kSinex) + " --sites BADG,HOB2,SAVO,SUTH,ZECK,TOW2 --day 2016-044"
                                           " --interval 300 --systems G --out " + (*dir_ / "sim").string());
    ASSERT_EQ(sim.status, 0) << sim.out;
    // Five stations in obs/, the sixth kept aside (added later: a changed input).
    fs::rename(*dir_ / "sim" / "obs" / "TOW200XXX_S_20160440000_01D_05M_MO.rnx", *dir_ / "TOW2.rnx");
    std::ofstream(*dir_ / "no-cache.yaml") << "pod:\n  step_cache: false\n";
    std::ofstream(*dir_ / "convergence.yaml") << "pod:\n  convergence_m: 0.003\n";
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string pod(const fs::path& out, const std::string& config = "") {
    return (config.empty() ? "" : "--config " + (*dir_ / config).string() + " ") + "pod --day 2016-044 --obs " +
           (*dir_ / "sim" / "obs").string() + " --apriori " + data(kPrev) + " --stations " + data(kSinex) +
           " --systems G --interval 600 --sats G01,G02,G03,G05,G06,G07,G08,G09,G10,G11,G12,G13,G14,G15,G16,G17,G18,G20,G21,G22 --out " + out.string();
  }
  static std::map<std::string, bool> cached(const fs::path& out) {
    std::map<std::string, bool> m;
    const nlohmann::json j = readJson(out / "pod.json");  // kept: the loop below refers into it
    for (const auto& s : j["steps"]) m[s["name"].get<std::string>()] = s["cached"].get<bool>();
    return m;
  }
  static fs::path* dir_;
};
fs::path* PodRestart::dir_ = nullptr;

}  // namespace

TEST_F(PodRestart, KilledRunsLeaveNoPartialProduct) {
  MICHI_REQUIRE_DATA(kPrev);
  MICHI_REQUIRE_DATA(kDay);
  MICHI_REQUIRE_DATA(kSinex);
  const fs::path out = *dir_ / "pod-kill";
  // Killed in the iterations of the first run: no product at all.
  ASSERT_TRUE(runAndKillAt(pod(out), "iteration 1:"));
  EXPECT_FALSE(fs::exists(out / "products") && !fs::is_empty(out / "products"));
  // A complete run, then runs killed later (in the products step, after it; the saved steps
  // make them quick): products/ is always the complete set.
  const auto full = michi::test::runMichi(pod(out));
  ASSERT_EQ(full.status, 0) << full.out;
  EXPECT_TRUE(temporaries(out).empty()) << temporaries(out).front();
  const std::string sp3 = slurp(out / "products" / kSp3);
  for (const char* trigger : {"step 5: products", "products done"}) {
    SCOPED_TRACE(trigger);
    EXPECT_TRUE(runAndKillAt(pod(out), trigger));
    std::size_t present = 0;
    for (const auto& e : fs::directory_iterator(out / "products")) {
      ++present;
      EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
    }
    EXPECT_EQ(present, 4u);  // the four products, each complete: they read back
    std::string args = "inspect";
    for (const char* p : kProducts) {
      args += ' ';
      args += (out / "products" / p).string();
    }
    const auto inspect = michi::test::runMichi(args);
    EXPECT_EQ(inspect.status, 0) << inspect.out;
    EXPECT_EQ(slurp(out / "products" / kSp3), sp3);  // the same inputs give the same orbits
    for (const auto& t : temporaries(out)) std::printf("left by the killed run: %s\n", t.c_str());
  }
  // Killed in the iterations with products present: they stay, complete.
  ASSERT_TRUE(runAndKillAt(pod(out, "no-cache.yaml"), "iteration 1:"));
  EXPECT_EQ(slurp(out / "products" / kSp3), sp3);
  // The next run removes what the killed ones left and completes.
  const auto again = michi::test::runMichi(pod(out));
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_TRUE(temporaries(out).empty()) << temporaries(out).front();
  EXPECT_EQ(slurp(out / "products" / kSp3), sp3);
}

TEST_F(PodRestart, RerunRestoresTheSavedSteps) {
  MICHI_REQUIRE_DATA(kPrev);
  MICHI_REQUIRE_DATA(kDay);
  MICHI_REQUIRE_DATA(kSinex);
  const fs::path out = *dir_ / "pod-cache";
  const auto first = michi::test::runMichi(pod(out));
  ASSERT_EQ(first.status, 0) << first.out;
  EXPECT_FALSE(cached(out)["a priori orbits"]);
  EXPECT_FALSE(cached(out)["iterations"]);
  EXPECT_TRUE(fs::exists(out / "steps" / "apriori_orbits.json"));
  EXPECT_TRUE(fs::exists(out / "steps" / "solution.json"));
  std::map<std::string, std::string> products;
  for (const char* p : kProducts) products[p] = slurp(out / "products" / p);
  const nlohmann::json j1 = readJson(out / "pod.json");
  // The same inputs: both steps restored, the same products byte for byte, the same figures.
  const auto second = michi::test::runMichi(pod(out));
  ASSERT_EQ(second.status, 0) << second.out;
  EXPECT_NE(second.out.find("restored from the saved step"), std::string::npos);
  EXPECT_TRUE(cached(out)["a priori orbits"]);
  EXPECT_TRUE(cached(out)["iterations"]);
  EXPECT_FALSE(cached(out)["preprocessing"]);
  for (const char* p : kProducts) EXPECT_EQ(slurp(out / "products" / p), products[p]) << p;
  const nlohmann::json j2 = readJson(out / "pod.json");
  EXPECT_EQ(j2["sigma0"], j1["sigma0"]);
  EXPECT_EQ(j2["phase_rms_m"], j1["phase_rms_m"]);
  EXPECT_EQ(j2["iterations"], j1["iterations"]);
  // The same per satellite, but for the x0 correction: against the a priori orbit propagated
  // from the restored initial state instead of the fit's (they differ by nanometres).
  ASSERT_EQ(j2["satellites"].size(), j1["satellites"].size());
  for (std::size_t i = 0; i < j1["satellites"].size(); ++i) {
    nlohmann::json a = j1["satellites"][i], b = j2["satellites"][i];
    EXPECT_NEAR(a["x0_correction_m"].get<double>(), b["x0_correction_m"].get<double>(), 1e-6);
    a.erase("x0_correction_m");
    b.erase("x0_correction_m");
    EXPECT_EQ(a, b);
  }
  // A changed key of the "pod" section: the a priori orbits restored, the solution recomputed.
  const auto changed = michi::test::runMichi(pod(out, "convergence.yaml"));
  ASSERT_EQ(changed.status, 0) << changed.out;
  EXPECT_TRUE(cached(out)["a priori orbits"]);
  EXPECT_FALSE(cached(out)["iterations"]);
  // One more station file: the solution recomputed, with six stations.
  fs::copy_file(*dir_ / "TOW2.rnx", *dir_ / "sim" / "obs" / "TOW200XXX_S_20160440000_01D_05M_MO.rnx");
  const auto added = michi::test::runMichi(pod(out, "convergence.yaml"));
  fs::remove(*dir_ / "sim" / "obs" / "TOW200XXX_S_20160440000_01D_05M_MO.rnx");
  ASSERT_EQ(added.status, 0) << added.out;
  EXPECT_TRUE(cached(out)["a priori orbits"]) << added.out;
  EXPECT_FALSE(cached(out)["iterations"]);
  EXPECT_EQ(readJson(out / "pod.json")["stations"].size(), 6u);
  EXPECT_NE(slurp(out / "products" / kSp3), products[kSp3]);
}

// A long arc (--long-arc 24: the a priori ESA positions of 2016-02-12 as observations of the
// orbit): the positions are part of the saved a priori step. A run whose a priori step is
// restored (a changed key of the solution) gives the figures of a fresh run with that key.
TEST_F(PodRestart, LongArcSamplesAreRestored) {
  MICHI_REQUIRE_DATA(kPrev);
  MICHI_REQUIRE_DATA(kDay);
  MICHI_REQUIRE_DATA(kSinex);
  const fs::path out = *dir_ / "pod-long", fresh = *dir_ / "pod-long-fresh";
  const auto first = michi::test::runMichi(pod(out) + " --long-arc 24");
  ASSERT_EQ(first.status, 0) << first.out;
  const auto restored = michi::test::runMichi(pod(out, "convergence.yaml") + " --long-arc 24");
  ASSERT_EQ(restored.status, 0) << restored.out;
  EXPECT_TRUE(cached(out)["a priori orbits"]);
  EXPECT_FALSE(cached(out)["iterations"]);
  const auto again = michi::test::runMichi(pod(fresh, "convergence.yaml") + " --long-arc 24");
  ASSERT_EQ(again.status, 0) << again.out;
  const nlohmann::json a = readJson(out / "pod.json"), b = readJson(fresh / "pod.json");
  EXPECT_EQ(a["long_arc_h"].get<double>(), 24.0);
  EXPECT_NEAR(a["sigma0"].get<double>(), b["sigma0"].get<double>(), 1e-9);
  ASSERT_EQ(a["satellites"].size(), b["satellites"].size());
  for (std::size_t i = 0; i < a["satellites"].size(); ++i) {
    const auto &sa = a["satellites"][i], &sb = b["satellites"][i];
    if (!sa["used"].get<bool>()) continue;
    // esa18835.sp3: 96 epochs (00:00-23:45, 15 min) of 2016-02-12, every satellite in each.
    EXPECT_EQ(sa["long_arc_samples"].get<int>(), 96) << sa["prn"];
    EXPECT_EQ(sb["long_arc_samples"].get<int>(), 96) << sb["prn"];
    EXPECT_NEAR(sa["long_arc_rms_m"].get<double>(), sb["long_arc_rms_m"].get<double>(), 1e-6) << sa["prn"];
    EXPECT_LT(sa["long_arc_rms_m"].get<double>(), 0.05) << sa["prn"];
  }
}
