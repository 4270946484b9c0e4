// The Slurm adapter: sbatch, squeue and scancel run as commands (fork and exec, their output
// read through pipes), as a user would type them; no Slurm library is linked. They talk to the
// cluster the environment names (SLURM_CONF), as they do from a shell.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace graspsim {

// A command that ran: its exit status (-1 when it did not start or was killed) and its output.
struct CommandResult {
  int status{-1};
  std::string out;
  std::string err;
};

// Runs argv[0] (looked up on PATH) with the arguments, its standard input empty.
CommandResult RunCommand(const std::vector<std::string>& argv);

// Slurm not reachable, a command missing or refusing: the message says which and why.
class SlurmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SlurmClient {
 public:
  // Throws SlurmError unless the controller answers (sinfo): SLURM_CONF naming no file, the
  // commands missing, the controller down.
  void Check() const;
  // sbatch --parsable ARGS SCRIPT; returns the job id.
  std::string Submit(const std::string& script_path, const std::vector<std::string>& args = {}) const;
  // The jobs of `job_ids` (array tasks too) still in the queue: their id (123 or 123_4) -> state.
  std::map<std::string, std::string> Queued(const std::vector<std::string>& job_ids) const;
  // scancel JOB (an array by its master id); errors are ignored.
  void Cancel(const std::string& job_id) const;
};

}  // namespace graspsim
