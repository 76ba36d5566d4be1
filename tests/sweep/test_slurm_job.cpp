// The Slurm job-array script: its directives, the shard expression, quoting, and bash's own
// syntax check (bash -n) of the text.
#include <gtest/gtest.h>

#include <cstdlib>

#include "tests/sweep/sweep_test_util.hpp"
#include "tools/sweep/slurm_job.hpp"

namespace bipednav::sweep {
namespace {

TEST(SlurmJob, ScriptHasTheArrayAndRunsOneShardPerTask) {
  SlurmJob job;
  job.name = "forest_vs_speed";
  job.program = "/opt/bipednav/bin/bipednav";
  job.manifest = "/data/my sweeps/m.yaml";
  job.out_dir = "/data/out";
  job.shards = 12;
  job.cpus_per_task = 2;
  job.max_parallel = 4;
  job.partition = "short";
  job.time_limit = "1:00:00";
  job.run_timeout_s = 600;
  const std::string s = SbatchScript(job);
  for (const char* want :
       {"#!/bin/bash\n", "#SBATCH --job-name=bipednav-forest_vs_speed\n", "#SBATCH --array=1-12%4\n",
        "#SBATCH --cpus-per-task=2\n", "#SBATCH --partition=short\n", "#SBATCH --time=1:00:00\n",
        "#SBATCH --output=/data/out/slurm/shard-%a.log\n",
        "exec '/opt/bipednav/bin/bipednav' sweep '/data/my sweeps/m.yaml' --out '/data/out' --shard "
        "\"${SLURM_ARRAY_TASK_ID}/12\" --jobs 2 --run-timeout 600\n"}) {
    EXPECT_NE(s.find(want), std::string::npos) << "missing " << want << "\nin:\n" << s;
  }
  job.max_parallel = 0;
  job.partition.clear();
  const std::string plain = SbatchScript(job);
  EXPECT_NE(plain.find("#SBATCH --array=1-12\n"), std::string::npos);
  EXPECT_EQ(plain.find("--partition"), std::string::npos);
  const auto dir = FreshDir();
  WriteText(dir / "job.sbatch", s);
  EXPECT_EQ(std::system(("bash -n '" + (dir / "job.sbatch").string() + "'").c_str()), 0);
}

}  // namespace
}  // namespace bipednav::sweep
