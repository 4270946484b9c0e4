#include "corpus/slurm.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace graspsim {
namespace {

std::string Joined(const std::vector<std::string>& argv) {
  std::string s;
  for (const std::string& a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

std::string Where() {
  const char* conf = std::getenv("SLURM_CONF");
  return conf && *conf ? std::string(" (SLURM_CONF=") + conf + ")" : std::string(" (SLURM_CONF not set)");
}

std::string FirstLine(const std::string& s) {
  std::string t = s.substr(0, s.find('\n'));
  return t.empty() ? "no message" : t;
}

}  // namespace

CommandResult RunCommand(const std::vector<std::string>& argv) {
  CommandResult result;
  int out_pipe[2] = {-1, -1}, err_pipe[2] = {-1, -1}, exec_pipe[2] = {-1, -1};
  if (pipe2(out_pipe, O_CLOEXEC) != 0 || pipe2(err_pipe, O_CLOEXEC) != 0 || pipe2(exec_pipe, O_CLOEXEC) != 0) {
    result.err = std::string("pipe: ") + std::strerror(errno);
    for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1], exec_pipe[0], exec_pipe[1]})
      if (fd >= 0) close(fd);
    return result;
  }
  std::vector<char*> args;  // built before fork: the child only calls async-signal-safe functions
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    result.err = std::string("fork: ") + std::strerror(errno);
    for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1], exec_pipe[0], exec_pipe[1]}) close(fd);
    return result;
  }
  if (pid == 0) {
    const int null = open("/dev/null", O_RDONLY);
    if (null >= 0) dup2(null, 0);
    dup2(out_pipe[1], 1);  // dup2 clears close-on-exec on the copies
    dup2(err_pipe[1], 2);
    execvp(args[0], args.data());
    const int e = errno;  // exec failed: tell the parent why
    (void)!write(exec_pipe[1], &e, sizeof(e));
    _exit(127);
  }
  for (int fd : {out_pipe[1], err_pipe[1], exec_pipe[1]}) close(fd);
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  int open_fds = 2;
  while (open_fds > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[4096];
      const ssize_t n = read(fds[k].fd, buf, sizeof(buf));
      if (n > 0) {
        sinks[k]->append(buf, static_cast<size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open_fds;
      }
    }
  }
  for (const pollfd& p : fds)
    if (p.fd >= 0) close(p.fd);
  int exec_errno = 0;
  const bool exec_failed = read(exec_pipe[0], &exec_errno, sizeof(exec_errno)) == sizeof(exec_errno);
  close(exec_pipe[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (exec_failed) {
    result.status = -1;
    result.err = argv[0] + ": " + std::strerror(exec_errno);
  } else {
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  return result;
}

void SlurmClient::Check() const {
  const char* conf = std::getenv("SLURM_CONF");
  if (conf && *conf && access(conf, R_OK) != 0)
    throw SlurmError(std::string("SLURM_CONF names ") + conf + ", which cannot be read: " + std::strerror(errno));
  const CommandResult r = RunCommand({"sinfo", "--noheader", "--format=%P"});
  if (r.status != 0)
    throw SlurmError("Slurm is not reachable" + Where() + ": sinfo: " + FirstLine(r.err.empty() ? r.out : r.err));
}

std::string SlurmClient::Submit(const std::string& script_path, const std::vector<std::string>& args) const {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back(script_path);
  const CommandResult r = RunCommand(argv);
  if (r.status != 0)
    throw SlurmError("Slurm is not reachable or refused the job" + Where() + ": " + Joined(argv) + ": " +
                     FirstLine(r.err.empty() ? r.out : r.err));
  // --parsable prints "id" or "id;cluster".
  const std::string id = r.out.substr(0, r.out.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw SlurmError("sbatch printed no job id" + Where() + ": '" + FirstLine(r.out) + "'");
  return id;
}

std::map<std::string, std::string> SlurmClient::Queued(const std::vector<std::string>& job_ids) const {
  std::string ids;
  for (const std::string& id : job_ids) ids += (ids.empty() ? "" : ",") + id;
  const CommandResult r = RunCommand({"squeue", "--noheader", "--array", "--format=%i %T", "--jobs=" + ids});
  std::map<std::string, std::string> out;
  if (r.status != 0) {
    // Jobs the controller has forgotten are not queued; anything else is an unreachable Slurm.
    if (r.err.find("Invalid job id") != std::string::npos) return out;
    throw SlurmError("squeue failed" + Where() + ": " + FirstLine(r.err));
  }
  std::istringstream lines(r.out);
  std::string id, state;
  while (lines >> id >> state) out[id] = state;
  return out;
}

void SlurmClient::Cancel(const std::string& job_id) const { RunCommand({"scancel", job_id}); }

}  // namespace graspsim
