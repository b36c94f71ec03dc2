// The cluster engines against the local one: a real single-node Slurm cluster (munged,
// slurmctld and slurmd started in a temporary folder by tools/slurm_test_cluster.sh and stopped
// at the end) runs a dozen runs through --engine slurm, and GNU parallel through --engine
// parallel; results.csv and the maps must equal the local engine's byte for byte. Label
// "cluster": needs root and the packages of `tools/setup.sh --tests` (slurm-wlm, munge, parallel).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>

#include "support/reliability_support.hpp"
#include "support/sweep_test_support.hpp"

namespace ff::test {
namespace {

class Cluster : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    write_text(*dir_ / "sweep.toml", dozen_runs_sweep(3));
    const auto local = run_formflight("sweep " + quoted(*dir_ / "sweep.toml") + " --out " + quoted(*dir_ / "local") +
                                      " --jobs 2 --quiet");
    ASSERT_EQ(local.exit_code, 0) << local.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static TempDir* dir_;
};
TempDir* Cluster::dir_ = nullptr;

TEST_F(Cluster, SlurmJobArrayGivesTheLocalEngineBytes) {
  const char* script = std::getenv("FORMFLIGHT_SLURM_CLUSTER_SCRIPT");
  ASSERT_NE(script, nullptr) << "run through ctest (it names tools/slurm_test_cluster.sh)";
  ASSERT_EQ(::geteuid(), 0u) << "the test cluster's daemons need root";
  const auto cluster = *dir_ / "cluster";
  std::filesystem::create_directories(cluster);
  // munged (running as the munge user) must reach its folders inside the test's folder.
  std::filesystem::permissions(dir_->path(), std::filesystem::perms::group_exec | std::filesystem::perms::others_exec,
                               std::filesystem::perm_options::add);
  const std::string start =
      "bash " + quoted(script) + " start " + quoted(cluster) + " >" + quoted(*dir_ / "c.log") + " 2>&1";
  const int started = std::system(start.c_str());
  struct Stop {
    std::string command;
    ~Stop() { (void)std::system(command.c_str()); }
  } stop{"bash " + quoted(script) + " stop " + quoted(cluster)};
  ASSERT_EQ(started, 0) << read_text(*dir_ / "c.log");
  ::setenv("SLURM_CONF", (cluster / "slurm.conf").c_str(), 1);

  const auto slurm = run_formflight("sweep " + quoted(*dir_ / "sweep.toml") + " --out " + quoted(*dir_ / "slurm") +
                                    " --engine slurm --quiet");
  ASSERT_EQ(slurm.exit_code, 0) << slurm.err;
  EXPECT_NE(read_text(*dir_ / "slurm/slurm/array.sbatch").find("#SBATCH --array=0-3\n"), std::string::npos);
  EXPECT_EQ(campaign_outputs(*dir_ / "slurm"), campaign_outputs(*dir_ / "local"));

  // --no-wait returns at once; status and collect finish the job.
  const auto submitted = run_formflight("sweep " + quoted(*dir_ / "sweep.toml") + " --out " + quoted(*dir_ / "later") +
                                        " --engine slurm --no-wait --quiet");
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  ProcessResult status;
  for (int k = 0; k < 600; ++k) {
    status = run_formflight("sweep status " + quoted(*dir_ / "later"));
    if (status.exit_code == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ASSERT_EQ(status.exit_code, 0) << status.out;
  const auto collected = run_formflight("sweep collect " + quoted(*dir_ / "later") + " --quiet");
  ASSERT_EQ(collected.exit_code, 0) << collected.err;
  EXPECT_EQ(campaign_outputs(*dir_ / "later"), campaign_outputs(*dir_ / "local"));
}

TEST_F(Cluster, GnuParallelGivesTheLocalEngineBytes) {
  const auto parallel = run_formflight("sweep " + quoted(*dir_ / "sweep.toml") + " --out " +
                                       quoted(*dir_ / "parallel") + " --engine parallel --jobs 2 --quiet");
  ASSERT_EQ(parallel.exit_code, 0) << parallel.err;
  EXPECT_EQ(campaign_outputs(*dir_ / "parallel"), campaign_outputs(*dir_ / "local"));
  // A perturbed campaign differs (the comparison is live).
  write_text(*dir_ / "other.toml", "escape_km = 100.0\n" + dozen_runs_sweep(3));
  const auto other = run_formflight("sweep " + quoted(*dir_ / "other.toml") + " --out " + quoted(*dir_ / "other") +
                                    " --engine parallel --jobs 2 --quiet");
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_NE(campaign_outputs(*dir_ / "other").at("results.csv"), campaign_outputs(*dir_ / "local").at("results.csv"));
}

}  // namespace
}  // namespace ff::test
