#include "tests/support/farm/FarmHarness.h"

#include <OpenImageIO/imageio.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "farm/BlobHash.h"
#include "proto/Endpoint.h"

namespace ribfarm::test {
namespace fs = std::filesystem;

namespace {

std::string scratchDir() {
  static std::atomic<int> counter{0};
  return "/tmp/ribfarm-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
}

// The endpoint a command line's `endpoint` means, for the harness's own client.
std::string clientEndpoint(const std::string& endpoint) {
  std::string error;
  return proto::parseEndpoint(endpoint, error).value_or(endpoint);
}

// Starts args[0] with args, its standard output and error going to `fd` (left as they are
// when fd < 0); the caller's copy of fd stays open.
pid_t spawnWithOutput(const std::vector<std::string>& args, int fd) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (fd >= 0) {
      dup2(fd, STDERR_FILENO);
      dup2(fd, STDOUT_FILENO);
    }
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

FarmHarness::FarmHarness(std::string endpoint)
    : dir_(scratchDir()),
      endpoint_(endpoint.empty() ? "ipc://" + dir_ + "/coordinator" : std::move(endpoint)),
      client_(clientEndpoint(endpoint_), std::chrono::seconds(5)) {
  fs::remove_all(dir_);
  fs::create_directories(dir_);
}

void FarmHarness::killNow(pid_t pid) {
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

FarmHarness::~FarmHarness() {
  for (pid_t pid : started_) {
    kill(pid, SIGKILL);
    kill(pid, SIGCONT);
    waitpid(pid, nullptr, 0);
  }
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

pid_t startProcess(const std::vector<std::string>& args, const std::string& log) {
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  const pid_t pid = spawnWithOutput(args, fd);
  if (fd >= 0) close(fd);
  return pid;
}

pid_t FarmHarness::spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = startProcess(args, log);
  started_.push_back(pid);
  return pid;
}

void FarmHarness::useEndpoints(std::string endpoints) {
  endpoint_ = std::move(endpoints);
  client_ = farmclient::FarmClient(endpoint_, std::chrono::seconds(5));
}

pid_t FarmHarness::startCoordinator(const std::vector<std::string>& extra) {
  return startCoordinatorAt(endpoint_, "coordinator", extra);
}

pid_t FarmHarness::startCoordinatorAt(const std::string& listen, const std::string& logName,
                                      const std::vector<std::string>& extra) {
  std::vector<std::string> args{RIBFARM_COORDINATOR_BIN, "--listen", listen};
  if (stateDatabase_.empty()) args.insert(args.end(), {"--state", dir_ + "/state"});
  else args.insert(args.end(), {"--state", stateDatabase_, "--state-files", dir_ + "/state"});
  // Jobs write inside the scratch directory unless the test names its own roots.
  if (std::find(extra.begin(), extra.end(), "--output-root") == extra.end()) args.insert(args.end(), {"--output-root", dir_});
  args.insert(args.end(), extra.begin(), extra.end());
  const auto listening = [&] {
    const std::string log = coordinatorLog(logName);
    size_t n = 0;
    for (size_t at = log.find("listening on"); at != std::string::npos; at = log.find("listening on", at + 1)) ++n;
    return n;
  };
  const size_t before = listening();
  const pid_t pid = spawn(args, dir_ + "/" + logName + ".log");
  // Until it listens, a client finds nothing there (and says so after 1.5 s, as it should to
  // a user); a coordinator that ends instead is left to the test, unreaped.
  waitFor(
      [&] {
        siginfo_t info{};
        return listening() > before || waitid(P_PID, id_t(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0 || info.si_pid != 0;
      },
      std::chrono::seconds(30));
  return pid;
}

pid_t FarmHarness::startWorker(int threads, const std::vector<std::string>& extra) {
  return startWorkerAt(endpoint_, threads, extra);
}

pid_t FarmHarness::startWorkerAt(const std::string& coordinator, int threads, const std::vector<std::string>& extra) {
  const int n = workers_++;
  std::vector<std::string> args{RIBFARM_WORKER_BIN, "--coordinator", coordinator, "--cache", dir_ + "/worker-" + std::to_string(n),
                                "--threads", std::to_string(threads), "--slots", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  return spawn(args, dir_ + "/worker-" + std::to_string(n) + ".log");
}

RibConnection::RibConnection(const std::string& port) {
  fd_ = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(uint16_t(std::stoi(port.empty() ? "0" : port)));
  inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
  // An answer that never comes fails the test instead of hanging it.
  timeval timeout{60, 0};
  if (fd_ >= 0) setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  if (fd_ >= 0 && connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(fd_);
    fd_ = -1;
  }
}

RibConnection::~RibConnection() {
  if (fd_ >= 0) close(fd_);
}

bool RibConnection::send(std::string_view bytes) {
  return fd_ >= 0 && ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) == ssize_t(bytes.size());
}

void RibConnection::end() {
  if (fd_ >= 0) shutdown(fd_, SHUT_WR);
}

std::string RibConnection::answer() {
  std::string text;
  char buffer[256];
  for (ssize_t n; fd_ >= 0 && (n = read(fd_, buffer, sizeof buffer)) > 0;) text.append(buffer, size_t(n));
  return text;
}

std::string FarmHarness::coordinatorLog(const std::string& log) const {
  return farm::readWholeFile(dir_ + "/" + log + ".log").value_or("");
}

std::string FarmHarness::ribPort() const {
  const int port = loggedPort("raw RIB on 127.0.0.1:");
  return port ? std::to_string(port) : std::string();
}

int FarmHarness::loggedPort(const std::string& prefix) const {
  int port = 0;
  waitFor(
      [&] {
        const std::string log = coordinatorLog();
        const auto at = log.find(prefix);
        if (at != std::string::npos) port = std::atoi(log.c_str() + at + prefix.size());
        return port > 0;
      },
      std::chrono::seconds(30));
  return port;
}

std::string FarmHarness::writeFile(const std::string& name, const std::string& text) const {
  std::string path = dir_ + "/" + name;
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

uint64_t FarmHarness::submit(const std::string& rib, const std::string& outDir, const std::string& buckets) {
  farmclient::JobSource source = farmclient::readJobSource(rib);
  ribfarm::v1::JobSubmit job;
  job.set_name(fs::path(rib).filename().string());
  job.set_out_dir(outDir);
  job.set_buckets(buckets);
  job.set_source_name(rib);
  job.set_rib(source.rib);
  for (auto& [path, data] : source.files) {
    auto* f = job.add_files();
    f->set_path(path);
    f->set_data(data);
  }
  auto reply = client_.submit(job);
  return reply ? reply->job_id() : 0;
}

bool FarmHarness::waitFor(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return done();
}

std::optional<ribfarm::v1::JobStatus> FarmHarness::waitJob(uint64_t job, std::chrono::milliseconds timeout) {
  std::optional<ribfarm::v1::JobStatus> last;
  bool ended = waitFor(
      [&] {
        auto list = client_.jobs(job);
        if (!list || list->jobs_size() == 0) return false;
        last = list->jobs(0);
        const std::string& s = last->state();
        return s == "done" || s == "failed" || s == "cancelled";
      },
      timeout);
  if (!ended) return std::nullopt;
  return last;
}

std::optional<ribfarm::v1::JobStatus> FarmHarness::jobStatus(uint64_t job) {
  auto list = client_.jobs(job);
  if (!list || list->jobs_size() == 0) return std::nullopt;
  return list->jobs(0);
}

bool FarmHarness::waitWorkers(int n, std::chrono::milliseconds timeout) {
  return waitFor(
      [&] {
        auto list = client_.workers();
        return list && list->workers_size() == n;
      },
      timeout);
}

std::map<pid_t, int> FarmHarness::runningTasksByWorker() {
  std::map<pid_t, int> out;
  auto list = client_.workers();
  if (!list) return out;
  for (const auto& w : list->workers()) {
    auto colon = w.host().rfind(':');
    if (colon == std::string::npos) continue;
    out[pid_t(std::stol(w.host().substr(colon + 1)))] += int(w.running());
  }
  return out;
}

int runProgram(const std::vector<std::string>& args, std::string& output) {
  char pattern[] = "/tmp/ribfarm-test-output-XXXXXX";
  int fd = mkstemp(pattern);
  const pid_t pid = spawnWithOutput(args, fd);
  int status = 0;
  waitpid(pid, &status, 0);
  close(fd);
  output = farm::readWholeFile(pattern).value_or("");
  unlink(pattern);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool renderWithRibrender(const std::string& rib, const std::string& outDir) {
  pid_t pid = fork();
  if (pid == 0) {
    int fd = open("/dev/null", O_WRONLY);
    dup2(fd, STDERR_FILENO);
    // From the RIB's directory, the job's root, where textures are opened by name.
    if (chdir(fs::path(rib).parent_path().c_str()) != 0) _exit(126);
    execl(RIBRENDER_BIN, RIBRENDER_BIN, "-o", outDir.c_str(), rib.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::string samePixels(const std::string& a, const std::string& b) {
  auto read = [](const std::string& path, OIIO::ImageSpec& spec, std::vector<float>& pixels) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return false;
    spec = in->spec();
    pixels.resize(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    return in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  };
  OIIO::ImageSpec sa, sb;
  std::vector<float> pa, pb;
  if (!read(a, sa, pa)) return a + ": cannot read";
  if (!read(b, sb, pb)) return b + ": cannot read";
  if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels || sa.x != sb.x || sa.y != sb.y)
    return "sizes differ";
  for (size_t i = 0; i < pa.size(); ++i)
    if (pa[i] != pb[i]) return "pixel value " + std::to_string(i) + " differs";
  return {};
}

std::string animationRib(int frames, int width, int height, int samples) {
  std::ostringstream rib;
  rib << "##RenderMan RIB\n";
  rib << "Format " << width << " " << height << " 1\nPixelSamples " << samples << " " << samples << "\n";
  rib << "Projection \"perspective\" \"fov\" 40\n";
  for (int f = 1; f <= frames; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame.%04d.tif", f);
    rib << "FrameBegin " << f << "\n  Display \"" << name << "\" \"file\" \"rgba\"\n";
    rib << "  Translate 0 -0.5 " << 6 + 0.25 * f << "\n  WorldBegin\n";
    rib << "    LightSource \"distantlight\" 1 \"from\" [1 2 -1] \"to\" [0 0 0]\n";
    rib << "    LightSource \"ambientlight\" 2 \"intensity\" 0.2\n";
    rib << "    Surface \"plastic\"\n    Polygon \"P\" [-4 0 -4 4 0 -4 4 0 4 -4 0 4]\n";
    for (int s = 0; s < 5; ++s)
      rib << "    AttributeBegin\n      Color [" << 0.2 * s << " 0.6 " << 1 - 0.15 * s << "]\n      Translate "
          << -2 + s << " " << 0.6 + 0.1 * ((s + f) % 3) << " " << s % 2 << "\n      Sphere 0.55 -0.55 0.55 360\n    AttributeEnd\n";
    rib << "  WorldEnd\nFrameEnd\n";
  }
  return rib.str();
}

std::string framesText(const ribfarm::v1::JobStatus& job) {
  std::string text = job.state() + " " + job.error() + "\n";
  for (const auto& f : job.frames()) {
    text += "frame " + std::to_string(f.number()) + " " + f.state();
    if (!f.waiting().empty()) text += " waiting [" + f.waiting() + "]";
    text += "\n";
    for (const auto& e : f.errors()) text += "  " + e + "\n";
  }
  return text;
}

int metricsPort(const FarmHarness& farm) { return farm.loggedPort("metrics on http://127.0.0.1:"); }

long metric(const std::string& page, const std::string& name) {
  const auto at = page.find("\n" + name + " ");
  return at == std::string::npos ? -1 : std::atol(page.c_str() + at + name.size() + 2);
}

}  // namespace ribfarm::test
