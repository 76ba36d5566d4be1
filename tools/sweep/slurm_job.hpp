// `bipednav sweep --slurm`: the sweep as a Slurm job array, one array task per shard. The script
// (OUT/slurm/sweep.sbatch) runs, in task I of N,
//   bipednav sweep MANIFEST --out OUT --shard $SLURM_ARRAY_TASK_ID/N --jobs C
// with the absolute paths of this program, the manifest and OUT (they must be on a file system
// every node sees), each task's output in OUT/slurm/shard-I.log. Tasks write
// OUT/shards/results-I-of-N.jsonl; `bipednav report OUT` merges them.
#pragma once

#include <string>

#include "nav/common/result.hpp"

namespace bipednav::sweep {

struct SlurmJob {
  std::string name;               // the sweep's name: job name bipednav-NAME
  std::string program;            // absolute path of bipednav
  std::string manifest;           // absolute
  std::string out_dir;            // absolute
  int shards = 1;                 // array tasks 1..N
  int cpus_per_task = 1;          // --cpus-per-task, and each task's --jobs
  int max_parallel = 0;           // > 0: at most K tasks at once (--array=1-N%K)
  std::string partition;          // empty: the cluster's default
  std::string time_limit;         // empty: the partition's default; else sbatch --time (e.g. 1:00:00)
  double run_timeout_s = 0.0;     // > 0: passed on as --run-timeout
};

/// The sbatch script text.
std::string SbatchScript(const SlurmJob& job);

struct Submission {
  std::string job_id;
  int exit_code = 0;  // sbatch's (with --wait: the job's; non-zero when a task failed)
  std::string output; // what sbatch printed
};

/// Runs `sbatch --parsable [--wait] SCRIPT` (sbatch from PATH); an error when it cannot start or
/// refuses the job (with its message).
Result<Submission> SubmitSbatch(const std::string& script, bool wait);

}  // namespace bipednav::sweep
