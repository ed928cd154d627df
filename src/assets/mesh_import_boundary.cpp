// A mesh import in a child process: fork, limits, a deadline kept by the parent with poll and
// kill, and the answer's binary form, decoded as untrusted input.
#include "assets/mesh_import_boundary.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <thread>

namespace unfurl {
namespace {

constexpr char kMagic[4] = {'U', 'M', 'S', '1'};
constexpr std::uint8_t kSceneAnswer = 1;
constexpr std::uint8_t kFailureAnswer = 2;
// the child's exit codes: memory refused (operator new failed), an exception escaped the body,
// the answer could not be written
constexpr int kExitNoMemory = 86;
constexpr int kExitThrew = 87;
constexpr int kExitWrite = 88;
// descriptors the child's answer and stderr take in it
constexpr int kAnswerFd = 3;
// stderr kept for the message, at most
constexpr std::size_t kStderrKept = 4096;

// --- the answer's binary form: little-endian as the machine is, lengths before their bytes ---

class Writer {
 public:
  explicit Writer(std::size_t reserve = 0) { out_.reserve(reserve); }
  void Bytes(const void* data, std::size_t n) { out_.append(static_cast<const char*>(data), n); }
  void U8(std::uint8_t v) { Bytes(&v, 1); }
  void U32(std::uint32_t v) { Bytes(&v, 4); }
  void I32(std::int32_t v) { Bytes(&v, 4); }
  void U64(std::uint64_t v) { Bytes(&v, 8); }
  void Text(const std::string& s) {
    U64(s.size());
    Bytes(s.data(), s.size());
  }
  void Floats(const std::vector<Eigen::Vector3f>& v) {
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "Vector3f is three packed floats");
    U64(v.size());
    Bytes(v.data(), v.size() * sizeof(Eigen::Vector3f));
  }
  void Indices(const std::vector<std::uint32_t>& v) {
    U64(v.size());
    Bytes(v.data(), v.size() * sizeof(std::uint32_t));
  }
  std::string Take() { return std::move(out_); }

 private:
  std::string out_;
};

struct Malformed {
  std::string what;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  void Bytes(void* data, std::size_t n, const char* what) {
    if (n > in_.size() - at_) throw Malformed{std::string("ends inside ") + what};
    std::memcpy(data, in_.data() + at_, n);
    at_ += n;
  }
  std::uint8_t U8(const char* what) {
    std::uint8_t v;
    Bytes(&v, 1, what);
    return v;
  }
  std::uint32_t U32(const char* what) {
    std::uint32_t v;
    Bytes(&v, 4, what);
    return v;
  }
  std::int32_t I32(const char* what) {
    std::int32_t v;
    Bytes(&v, 4, what);
    return v;
  }
  // a count of elements of `size` bytes each, which the bytes left must hold
  std::size_t Count(std::size_t size, const char* what) {
    std::uint64_t n;
    Bytes(&n, 8, what);
    if (n > (in_.size() - at_) / size) throw Malformed{std::string(what) + " count " + std::to_string(n) + " exceeds the answer"};
    return static_cast<std::size_t>(n);
  }
  std::string Text(const char* what) {
    std::string s(Count(1, what), '\0');
    Bytes(s.data(), s.size(), what);
    return s;
  }
  std::vector<Eigen::Vector3f> Floats(const char* what) {
    std::vector<Eigen::Vector3f> v(Count(sizeof(Eigen::Vector3f), what));
    Bytes(v.data(), v.size() * sizeof(Eigen::Vector3f), what);
    return v;
  }
  std::vector<std::uint32_t> Indices(const char* what) {
    std::vector<std::uint32_t> v(Count(sizeof(std::uint32_t), what));
    Bytes(v.data(), v.size() * sizeof(std::uint32_t), what);
    return v;
  }
  bool AtEnd() const { return at_ == in_.size(); }

 private:
  const std::string& in_;
  std::size_t at_ = 0;
};

ImportedScene DecodeScene(Reader& in) {
  ImportedScene scene;
  scene.root_is_unit = in.U8("the header") != 0;
  const std::size_t refused = in.Count(8, "the refused files");
  for (std::size_t i = 0; i < refused; ++i) scene.refused.push_back(in.Text("a refused file"));
  // a node takes at least its name's length, transform, parent and mesh count
  scene.nodes.resize(in.Count(8 + 16 * sizeof(float) + 4 + 8, "the nodes"));
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    ImportedNode& node = scene.nodes[i];
    node.name = in.Text("a node name");
    float m[16];
    in.Bytes(m, sizeof m, "a node transform");
    for (int k = 0; k < 16; ++k) node.T_PN(k / 4, k % 4) = static_cast<double>(m[k]);
    node.parent = in.I32("a node parent");
    // depth first: the root first, every other node after its parent, so the nodes form a tree
    if (i == 0 ? node.parent != -1 : (node.parent < 0 || static_cast<std::size_t>(node.parent) >= i)) {
      throw Malformed{"node " + std::to_string(i) + " has parent " + std::to_string(node.parent)};
    }
    if (i > 0) scene.nodes[static_cast<std::size_t>(node.parent)].children.push_back(static_cast<std::uint32_t>(i));
    node.meshes = in.Indices("a node's meshes");
  }
  // a mesh takes at least its name's length, a flag and three counts
  scene.meshes.resize(in.Count(8 + 1 + 3 * 8, "the meshes"));
  for (ImportedMesh& mesh : scene.meshes) {
    mesh.name = in.Text("a mesh name");
    mesh.triangles = in.U8("a mesh") != 0;
    mesh.positions = in.Floats("a mesh's positions");
    mesh.normals = in.Floats("a mesh's normals");
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) {
      throw Malformed{"a mesh has " + std::to_string(mesh.normals.size()) + " normals for " +
                      std::to_string(mesh.positions.size()) + " positions"};
    }
    mesh.indices = in.Indices("a mesh's triangles");
    if (mesh.indices.size() % 3 != 0) throw Malformed{"a mesh's triangle indices are not a multiple of 3"};
  }
  return scene;
}

// --- the child ---

// what the child does when operator new cannot have more memory: say so by its exit code
void OutOfMemory() { ::_exit(kExitNoMemory); }

// the process's mapped address space now, bytes
std::uint64_t MappedBytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  unsigned long long pages = 0;
  if (f != nullptr) {
    if (std::fscanf(f, "%llu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

bool WriteAll(int fd, const void* data, std::size_t size) {
  const char* bytes = static_cast<const char*>(data);
  std::size_t at = 0;
  while (at < size) {
    const ssize_t n = ::send(fd, bytes + at, size - at, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += static_cast<std::size_t>(n);
  }
  return true;
}

bool ReadAll(int fd, void* data, std::size_t size) {
  char* bytes = static_cast<char*>(data);
  std::size_t at = 0;
  while (at < size) {
    const ssize_t n = ::read(fd, bytes + at, size - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += static_cast<std::size_t>(n);
  }
  return true;
}

// a request or an answer: its length, then its bytes
bool SendMessage(int fd, const std::string& bytes) {
  const std::uint64_t size = bytes.size();
  return WriteAll(fd, &size, sizeof size) && WriteAll(fd, bytes.data(), bytes.size());
}

void SetLimit(int resource, rlim_t value) {
  rlimit limit{};
  if (::getrlimit(resource, &limit) != 0) return;
  limit.rlim_cur = limit.rlim_max == RLIM_INFINITY ? value : std::min(value, limit.rlim_max);
  ::setrlimit(resource, &limit);
}

[[noreturn]] void RunChild(const IsolatedWorker::Body& body, const ImportLimits& limits,
                           std::uint64_t budget, int socket_fd, int stderr_fd) {
  // the parent's socket on a descriptor of its own, stderr to the parent, nothing else open
  const int socket_high = ::fcntl(socket_fd, F_DUPFD, 10);
  const int stderr_high = ::fcntl(stderr_fd, F_DUPFD, 10);
  ::dup2(stderr_high, STDERR_FILENO);
  ::dup2(socket_high, kAnswerFd);
  const int null_fd = ::open("/dev/null", O_RDWR);
  if (null_fd >= 0) {
    ::dup2(null_fd, STDIN_FILENO);
    ::dup2(null_fd, STDOUT_FILENO);
  }
  ::syscall(SYS_close_range, kAnswerFd + 1, ~0U, 0);
  // gone with the parent; a user's Ctrl-C ends it as it would have ended the import
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  ::signal(SIGPIPE, SIG_DFL);
  SetLimit(RLIMIT_NOFILE, static_cast<rlim_t>(std::max(limits.open_files, kAnswerFd + 1)));
  SetLimit(RLIMIT_CORE, 0);
  SetLimit(RLIMIT_FSIZE, 0);  // an importer writes no files
  std::set_new_handler(OutOfMemory);
  // one request after another until the parent closes its end
  while (true) {
    std::uint64_t size = 0;
    if (!ReadAll(kAnswerFd, &size, sizeof size)) ::_exit(0);
    std::string request;
    std::string answer;
    try {
      request.resize(static_cast<std::size_t>(size));
      if (!ReadAll(kAnswerFd, request.data(), request.size())) ::_exit(0);
      // each file its own budget above what the child maps now, not what is left of the first
      // file's (glibc keeps freed heap mapped; the soft limit may rise again to the hard one)
      SetLimit(RLIMIT_AS, static_cast<rlim_t>(MappedBytes() + budget));
      answer = body(request);
    } catch (const std::bad_alloc&) {
      ::_exit(kExitNoMemory);
    } catch (...) {
      ::_exit(kExitThrew);
    }
    if (!SendMessage(kAnswerFd, answer)) ::_exit(kExitWrite);
  }
}

// --- the parent ---

std::string SignalName(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGPIPE: return "SIGPIPE";
    case SIGXFSZ: return "SIGXFSZ";
    case SIGTRAP: return "SIGTRAP";
    default: return "signal " + std::to_string(sig);
  }
}

// the last non-empty line of what the child wrote to stderr, on one line
std::string LastLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  const std::size_t start = text.find_last_of('\n');
  if (start != std::string::npos) text = text.substr(start + 1);
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 32) c = ' ';
  }
  if (text.size() > 200) text = text.substr(0, 200) + "...";
  return text;
}

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

}  // namespace

std::string EncodeImportedScene(const ImportedScene& scene) {
  // the bytes counted first and reserved: a large mesh's answer is not moved as it grows
  std::size_t bytes = 64;
  for (const std::string& r : scene.refused) bytes += 8 + r.size();
  for (const ImportedNode& node : scene.nodes) bytes += 84 + node.name.size() + 4 * node.meshes.size();
  for (const ImportedMesh& mesh : scene.meshes) {
    bytes += 33 + mesh.name.size() + 12 * (mesh.positions.size() + mesh.normals.size()) + 4 * mesh.indices.size();
  }
  Writer out(bytes);
  out.Bytes(kMagic, sizeof kMagic);
  out.U8(kSceneAnswer);
  out.U8(scene.root_is_unit ? 1 : 0);
  out.U64(scene.refused.size());
  for (const std::string& r : scene.refused) out.Text(r);
  out.U64(scene.nodes.size());
  for (const ImportedNode& node : scene.nodes) {
    out.Text(node.name);
    float m[16];
    for (int k = 0; k < 16; ++k) m[k] = static_cast<float>(node.T_PN(k / 4, k % 4));
    out.Bytes(m, sizeof m);
    out.I32(node.parent);
    out.Indices(node.meshes);
  }
  out.U64(scene.meshes.size());
  for (const ImportedMesh& mesh : scene.meshes) {
    out.Text(mesh.name);
    out.U8(mesh.triangles ? 1 : 0);
    out.Floats(mesh.positions);
    out.Floats(mesh.normals);
    out.Indices(mesh.indices);
  }
  return out.Take();
}

std::string EncodeImportFailure(const std::string& text) {
  Writer out;
  out.Bytes(kMagic, sizeof kMagic);
  out.U8(kFailureAnswer);
  out.Text(text);
  return out.Take();
}

ImportedScene DecodeImportAnswer(const std::string& answer, const std::string& path, const SourceLoc& blame) {
  std::string failure;
  try {
    Reader in(answer);
    char magic[sizeof kMagic];
    in.Bytes(magic, sizeof magic, "the header");
    if (std::memcmp(magic, kMagic, sizeof magic) != 0) throw Malformed{"no header"};
    const std::uint8_t kind = in.U8("the header");
    if (kind == kFailureAnswer) {
      failure = in.Text("the failure");
      if (failure.empty()) throw Malformed{"an empty failure"};
    } else if (kind == kSceneAnswer) {
      ImportedScene scene = DecodeScene(in);
      if (!in.AtEnd()) throw Malformed{"bytes after the end"};
      return scene;
    } else {
      throw Malformed{"answer kind " + std::to_string(kind)};
    }
    if (!in.AtEnd()) throw Malformed{"bytes after the end"};
  } catch (const Malformed& m) {
    throw InputError(blame, path + ": mesh import failed: the importer's answer is malformed (" + m.what + ")");
  } catch (const std::bad_alloc&) {
    throw SystemError(path, "out of memory reading the mesh");
  }
  throw InputError(blame, path + ": " + failure);
}

IsolatedWorker::IsolatedWorker(Body body, const ImportLimits& limits) : body_(std::move(body)), limits_(limits) {}

IsolatedWorker::~IsolatedWorker() { Stop(); }

void IsolatedWorker::Stop() {
  if (socket_ >= 0) ::close(socket_);
  if (stderr_ >= 0) ::close(stderr_);
  socket_ = stderr_ = -1;
  if (pid_ > 0) {
    // an idle child exits when its socket closes; one that does not is killed
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = 0;
}

void IsolatedWorker::Start(const std::string& path) {
  // the child may map what the process maps now and `memory_bytes` more, within its own limit
  const std::uint64_t mapped = MappedBytes();
  budget_ = limits_.memory_bytes;
  rlimit as{};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    budget_ = std::min<std::uint64_t>(budget_, as.rlim_cur > mapped ? as.rlim_cur - mapped : 0);
  }
  int sockets[2];
  int err_pipe[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) {
    throw SystemError(path, std::string("cannot start the mesh importer: ") + std::strerror(errno));
  }
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    const int e = errno;
    ::close(sockets[0]);
    ::close(sockets[1]);
    throw SystemError(path, std::string("cannot start the mesh importer: ") + std::strerror(e));
  }
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = ::fork();
  if (pid == 0) RunChild(body_, limits_, budget_, sockets[1], err_pipe[1]);
  const int fork_errno = errno;
  ::close(sockets[1]);
  ::close(err_pipe[1]);
  if (pid < 0) {
    ::close(sockets[0]);
    ::close(err_pipe[0]);
    throw SystemError(path, std::string("cannot start the mesh importer: ") + std::strerror(fork_errno));
  }
  pid_ = pid;
  socket_ = sockets[0];
  stderr_ = err_pipe[0];
}

std::string IsolatedWorker::Call(const std::string& request, const std::string& path, const SourceLoc& blame,
                                 double time_s) {
  if (!(time_s > 0)) time_s = limits_.time_s;
  const std::string failed = path + ": mesh import failed: ";
  // a child that died while idle (a Ctrl-C that the parent survived) is started again
  if (pid_ > 0 && ::waitpid(pid_, nullptr, WNOHANG) == pid_) {
    pid_ = 0;
    Stop();
  }
  if (pid_ == 0) Start(path);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_s));

  // the request (a child that cannot take it shows as its end, below), then its answer: its
  // length and bytes, read with stderr until complete, the child's end or the deadline
  const bool sent = SendMessage(socket_, request);
  std::string answer;
  std::string err;
  std::uint64_t size = 0;
  bool have_size = false;
  bool ended = !sent;
  bool timed_out = false;
  bool too_long = false;
  char buffer[1 << 16];
  while (!ended) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd fds[2] = {{socket_, POLLIN, 0}, {stderr_, POLLIN, 0}};
    const int ready = ::poll(fds, stderr_ >= 0 ? 2 : 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno != EINTR) break;
    if (stderr_ >= 0 && (fds[1].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      const ssize_t n = ::read(stderr_, buffer, sizeof buffer);
      if (n > 0) {
        err.append(buffer, static_cast<std::size_t>(n));
        if (err.size() > 2 * kStderrKept) err.erase(0, err.size() - kStderrKept);
      } else if (n == 0) {
        ::close(stderr_);
        stderr_ = -1;
      }
    }
    if ((fds[0].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
    // no more than the answer: the next request's bytes are not read here
    const std::size_t want = have_size ? static_cast<std::size_t>(std::min<std::uint64_t>(size - answer.size(), sizeof buffer))
                                       : sizeof size - answer.size();
    const ssize_t n = ::read(socket_, buffer, want);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ended = true;
      break;
    }
    answer.append(buffer, static_cast<std::size_t>(n));
    if (!have_size && answer.size() == sizeof size) {
      std::memcpy(&size, answer.data(), sizeof size);
      answer.clear();
      have_size = true;
      // an answer larger than the child could have held is not one
      if (size > budget_ + (std::uint64_t{1} << 20)) {
        too_long = true;
        break;
      }
      answer.reserve(static_cast<std::size_t>(size));
    }
    if (have_size && answer.size() == size) return answer;
  }

  // no answer: the child is ended (killed at the deadline) and reaped, and says why
  const pid_t pid = pid_;
  if (timed_out || too_long) ::kill(pid, SIGKILL);
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) break;
    if (!timed_out && !too_long && Clock::now() >= deadline) {
      timed_out = true;
      ::kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  pid_ = 0;
  Stop();
  if (timed_out) throw InputError(blame, failed + "timed out after " + Seconds(time_s));
  if (too_long) throw InputError(blame, failed + "the importer's answer is malformed (longer than it could hold)");
  if (WIFSIGNALED(status)) {
    const std::string said = LastLine(err);
    throw InputError(blame, failed + "the importer crashed (" + SignalName(WTERMSIG(status)) +
                                (said.empty() ? "" : ": " + said) + ")");
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == kExitNoMemory) {
    throw InputError(blame, failed + "needs more than " + std::to_string(budget_ >> 20) + " MiB");
  }
  if (code != 0) throw InputError(blame, failed + "the importer failed (exit " + std::to_string(code) + ")");
  throw InputError(blame, failed + "the importer's answer is malformed (it ended before its answer did)");
}

std::string RunIsolated(const std::function<std::string()>& body, const ImportLimits& limits,
                        const std::string& path, const SourceLoc& blame) {
  IsolatedWorker worker([&body](const std::string&) { return body(); }, limits);
  return worker.Call("", path, blame);
}

}  // namespace unfurl
