// Replays a fuzz target without libFuzzer: every corpus file, then a fixed number of
// deterministic mutations of them (a seeded generator: bit flips, truncations, byte and
// dictionary-token insertions, chunk duplication and deletion, splices of two files).
// Fails on an escaped exception or an input running longer than the timeout; a crash or
// sanitizer report ends the process, after the case being run is printed.
//
//   <target>_replay [--mutations N] [--sanitized-mutations M] [--seed S] [--dict FILE]
//                   [--timeout SECONDS] [--save DIR] PATH...
//
// PATHs are files or folders of files (not recursive). M replaces N when GRASPSIM_SANITIZED is
// set. The input that failed, timed out or crashed is written to DIR (when given) as
// replay-failure-<k>, replay-timeout or replay-crash.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define GRASPSIM_REPLAY_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GRASPSIM_REPLAY_ASAN 1
#endif
#endif
#ifdef GRASPSIM_REPLAY_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<uint8_t>;

// The case being run, printed (and its input saved) if the process dies in it: the handlers
// use async-signal-safe calls only.
char g_case[512] = "";
const uint8_t* g_input = nullptr;
size_t g_input_size = 0;
char g_crash_path[4096] = "";
char g_timeout_path[4096] = "";

void WriteStderr(const char* text) { (void)!write(2, text, strlen(text)); }

void SaveInput(const char* path) {
  if (path[0] == '\0' || g_input == nullptr) return;
  const int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  (void)!write(fd, g_input, g_input_size);
  close(fd);
  WriteStderr("replay: input written to ");
  WriteStderr(path);
  WriteStderr("\n");
}

void PrintCase() {
  WriteStderr("replay: died while running ");
  WriteStderr(g_case);
  WriteStderr("\n");
  SaveInput(g_crash_path);
}

void OnFatalSignal(int sig) {
  PrintCase();
  signal(sig, SIG_DFL);
  raise(sig);
}

void OnTimeout(int) {
  WriteStderr("replay: FAIL timeout while running ");
  WriteStderr(g_case);
  WriteStderr("\n");
  SaveInput(g_timeout_path);
  _exit(1);
}

void InstallCrashReport() {
#ifdef GRASPSIM_REPLAY_ASAN
  __sanitizer_set_death_callback(PrintCase);  // the sanitizers keep SIGSEGV and friends
  signal(SIGABRT, OnFatalSignal);
#else
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) signal(sig, OnFatalSignal);
#endif
  signal(SIGALRM, OnTimeout);
}

// splitmix64: the same sequence on every platform and standard library.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  size_t Below(size_t n) { return n == 0 ? 0 : static_cast<size_t>(Next() % n); }

 private:
  uint64_t state_;
};

// Bytes the text formats care about.
const uint8_t kInteresting[] = {'0', '1', '9', '-', '+', '.', 'e', ' ', '\n', '\t', ':', ',', '[', ']',
                                '{', '}', '<', '>', '/', '"', '\'', '#', '&', '*', '!', '|', 0, 0xff, 0x7f, 0x80};

uint8_t InterestingByte(Rng* rng) {
  return rng->Below(2) ? kInteresting[rng->Below(sizeof(kInteresting))]
                       : static_cast<uint8_t>(rng->Next());
}

void Mutate(const std::vector<Bytes>& corpus, const std::vector<Bytes>& dict, Rng* rng, Bytes* b) {
  const size_t steps = 1 + rng->Below(3);
  for (size_t s = 0; s < steps; ++s) {
    switch (rng->Below(8)) {
      case 0:  // flip one bit
        if (!b->empty()) (*b)[rng->Below(b->size())] ^= static_cast<uint8_t>(1u << rng->Below(8));
        break;
      case 1:  // truncate
        b->resize(rng->Below(b->size() + 1));
        break;
      case 2: {  // insert 1..8 bytes
        const size_t at = rng->Below(b->size() + 1);
        const size_t n = 1 + rng->Below(8);
        Bytes bytes;
        for (size_t i = 0; i < n; ++i) bytes.push_back(InterestingByte(rng));
        b->insert(b->begin() + static_cast<std::ptrdiff_t>(at), bytes.begin(), bytes.end());
        break;
      }
      case 3: {  // duplicate a chunk somewhere
        if (b->empty()) break;
        const size_t from = rng->Below(b->size());
        const size_t n = 1 + rng->Below(std::min<size_t>(b->size() - from, 256));
        const Bytes chunk(b->begin() + static_cast<std::ptrdiff_t>(from),
                          b->begin() + static_cast<std::ptrdiff_t>(from + n));
        const size_t at = rng->Below(b->size() + 1);
        b->insert(b->begin() + static_cast<std::ptrdiff_t>(at), chunk.begin(), chunk.end());
        break;
      }
      case 4: {  // delete a chunk
        if (b->empty()) break;
        const size_t from = rng->Below(b->size());
        const size_t n = 1 + rng->Below(std::min<size_t>(b->size() - from, 64));
        b->erase(b->begin() + static_cast<std::ptrdiff_t>(from),
                 b->begin() + static_cast<std::ptrdiff_t>(from + n));
        break;
      }
      case 5:  // overwrite a byte
        if (!b->empty()) (*b)[rng->Below(b->size())] = InterestingByte(rng);
        break;
      case 6: {  // insert or overwrite with a dictionary token
        if (dict.empty()) break;
        const Bytes& token = dict[rng->Below(dict.size())];
        const size_t at = rng->Below(b->size() + 1);
        if (rng->Below(2) && at + token.size() <= b->size()) {
          std::copy(token.begin(), token.end(), b->begin() + static_cast<std::ptrdiff_t>(at));
        } else {
          b->insert(b->begin() + static_cast<std::ptrdiff_t>(at), token.begin(), token.end());
        }
        break;
      }
      case 7: {  // splice: this file's head, another file's tail
        const Bytes& other = corpus[rng->Below(corpus.size())];
        const size_t keep = rng->Below(b->size() + 1);
        const size_t from = rng->Below(other.size() + 1);
        b->resize(keep);
        b->insert(b->end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
        break;
      }
    }
  }
}

bool ReadFile(const fs::path& path, Bytes* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

// libFuzzer dictionary lines: name="value" with \\, \" and \xNN escapes; # starts a comment.
std::vector<Bytes> ReadDictionary(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "replay: cannot read dictionary %s\n", path.c_str());
    std::exit(2);
  }
  std::vector<Bytes> out;
  std::string line;
  while (std::getline(in, line)) {
    const size_t open = line.find('"');
    const size_t close = line.rfind('"');
    if (line.empty() || line[0] == '#' || open == std::string::npos || close <= open) continue;
    Bytes token;
    for (size_t i = open + 1; i < close; ++i) {
      if (line[i] == '\\' && i + 1 < close) {
        if (line[i + 1] == 'x' && i + 3 < close) {
          token.push_back(static_cast<uint8_t>(std::stoi(line.substr(i + 2, 2), nullptr, 16)));
          i += 3;
        } else {
          token.push_back(static_cast<uint8_t>(line[++i]));
        }
      } else {
        token.push_back(static_cast<uint8_t>(line[i]));
      }
    }
    if (!token.empty()) out.push_back(token);
  }
  return out;
}

[[noreturn]] void Usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s [--mutations N] [--sanitized-mutations M] [--seed S] [--dict FILE] "
               "[--timeout SECONDS] [--save DIR] PATH...\n",
               argv0);
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  long mutations = 2000;
  long sanitized_mutations = -1;
  uint64_t seed = 1;
  unsigned timeout = 10;
  std::string dict_path;
  std::string save_dir;
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) Usage(argv[0]);
      return argv[++i];
    };
    if (a == "--mutations") {
      mutations = std::stol(value());
    } else if (a == "--sanitized-mutations") {
      sanitized_mutations = std::stol(value());
    } else if (a == "--seed") {
      seed = std::stoull(value());
    } else if (a == "--timeout") {
      timeout = static_cast<unsigned>(std::stoul(value()));
    } else if (a == "--dict") {
      dict_path = value();
    } else if (a == "--save") {
      save_dir = value();
    } else if (a.rfind("--", 0) == 0) {
      Usage(argv[0]);
    } else {
      inputs.push_back(a);
    }
  }
  if (inputs.empty()) Usage(argv[0]);
  if (std::getenv("GRASPSIM_SANITIZED") && sanitized_mutations >= 0) mutations = sanitized_mutations;

  std::vector<std::string> names;
  std::vector<Bytes> corpus;
  for (const std::string& input : inputs) {
    std::vector<fs::path> files;
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
      for (const auto& entry : fs::directory_iterator(input))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
    } else {
      files.push_back(input);
    }
    for (const fs::path& f : files) {
      Bytes bytes;
      if (!ReadFile(f, &bytes)) {
        std::fprintf(stderr, "replay: cannot read %s\n", f.string().c_str());
        return 2;
      }
      names.push_back(f.string());
      corpus.push_back(std::move(bytes));
    }
  }
  if (corpus.empty()) {
    std::fprintf(stderr, "replay: no input files\n");
    return 2;
  }
  const std::vector<Bytes> dict = dict_path.empty() ? std::vector<Bytes>{} : ReadDictionary(dict_path);
  if (!save_dir.empty()) {
    std::snprintf(g_crash_path, sizeof(g_crash_path), "%s/replay-crash", save_dir.c_str());
    std::snprintf(g_timeout_path, sizeof(g_timeout_path), "%s/replay-timeout", save_dir.c_str());
  }
  InstallCrashReport();

  int failures = 0;
  const auto run = [&](const Bytes& bytes, const std::string& label) {
    std::snprintf(g_case, sizeof(g_case), "%s (%zu bytes)", label.c_str(), bytes.size());
    const int failures_before = failures;
    try {
      // A copy the size of the input, so reads past its end are caught under ASan.
      const std::unique_ptr<uint8_t[]> data(new uint8_t[bytes.size() + (bytes.empty() ? 1 : 0)]);
      std::copy(bytes.begin(), bytes.end(), data.get());
      g_input = data.get();
      g_input_size = bytes.size();
      alarm(timeout);
      LLVMFuzzerTestOneInput(data.get(), bytes.size());
      alarm(0);
      g_input = nullptr;
    } catch (const std::exception& e) {
      alarm(0);
      std::fprintf(stderr, "replay: FAIL %s: escaped %s\n", g_case, e.what());
      ++failures;
    } catch (...) {
      alarm(0);
      std::fprintf(stderr, "replay: FAIL %s: escaped a non-standard exception\n", g_case);
      ++failures;
    }
    if (failures > failures_before && !save_dir.empty()) {
      const fs::path out = fs::path(save_dir) / ("replay-failure-" + std::to_string(failures));
      std::ofstream(out, std::ios::binary)
          .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
      std::fprintf(stderr, "replay: input written to %s\n", out.string().c_str());
    }
  };

  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < corpus.size(); ++i) run(corpus[i], names[i]);
  Rng rng(seed);
  for (long m = 0; m < mutations; ++m) {
    const size_t pick = rng.Below(corpus.size());
    Bytes bytes = corpus[pick];
    Mutate(corpus, dict, &rng, &bytes);
    run(bytes, "mutation " + std::to_string(m) + " of " + names[pick] + " (seed " + std::to_string(seed) + ")");
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("replay: %zu corpus files, %ld mutations, %d failures, %.1f s\n", corpus.size(), mutations,
              failures, seconds);
  return failures == 0 ? 0 : 1;
}
