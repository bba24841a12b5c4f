#include "server/web/WebServer.h"

#include <httplib.h>

#include <stdexcept>

#include "server/web/ApiJson.h"
#include "server/web/StaticFiles.h"

namespace ribfarm::web {
namespace v1 = ribfarm::v1;
using nlohmann::json;

namespace {

std::optional<std::string> tokenOf(const WebSettings& settings) {
  std::string error;
  auto token = webToken(settings, error);
  if (!error.empty()) throw std::runtime_error(error);
  return token;
}

std::unique_ptr<httplib::Server> serverFor(const WebSettings& settings) {
  if (settings.certFile.empty()) return std::make_unique<httplib::Server>();
  auto tls = std::make_unique<httplib::SSLServer>(settings.certFile.c_str(), settings.keyFile.c_str());
  if (!tls->is_valid())
    throw std::runtime_error("--http-cert " + settings.certFile + " / --http-key " + settings.keyFile +
                             ": not a PEM certificate and its private key (or unreadable)");
  return tls;
}

void sendJson(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, json::error_handler_t::replace), "application/json");
}

void sendError(httplib::Response& res, int status, const std::string& error) { sendJson(res, status, {{"error", error}}); }

// The coordinator's answer of `kind`, or a 503 said and nullopt.
std::optional<v1::Envelope> askLoop(CoordinatorLink& link, const v1::Envelope& request, httplib::Response& res,
                                    v1::Envelope::BodyCase kind) {
  auto answer = link.ask(request);
  if (!answer || answer->body_case() != kind) {
    sendError(res, 503, "the coordinator did not answer");
    return std::nullopt;
  }
  return answer;
}

// One job's status (with its tasks when `tasks`), or a 404 / 503 said and nullopt.
std::optional<v1::JobStatus> oneJob(CoordinatorLink& link, uint64_t id, bool tasks, httplib::Response& res) {
  v1::Envelope ask;
  ask.mutable_status()->set_job_id(id);
  ask.mutable_status()->set_tasks(tasks);
  auto answer = askLoop(link, ask, res, v1::Envelope::kJobs);
  if (!answer) return std::nullopt;
  if (answer->jobs().jobs_size() != 1) {
    sendError(res, 404, "no job " + std::to_string(id));
    return std::nullopt;
  }
  return answer->jobs().jobs(0);
}

uint64_t idOf(const std::string& digits) {
  try {
    return std::stoull(digits);
  } catch (const std::exception&) {
    return 0;  // no job has id 0
  }
}

}  // namespace

WebServer::WebServer(const WebSettings& settings, zmq::context_t& context, const std::string& endpoint,
                     const std::string& peers)
    : auth_(tokenOf(settings)),
      link_(context, endpoint, peers),
      sampler_(link_, hub_),
      thumbnails_(settings.cacheDir),
      http_(serverFor(settings)),
      tls_(!settings.certFile.empty()) {
  http_->new_task_queue = [] { return new httplib::ThreadPool(kThreads); };
  http_->set_payload_max_length(kMaxBody);
  http_->set_read_timeout(5);
  http_->set_write_timeout(5);
  routes();
  port_ = settings.port == 0 ? http_->bind_to_any_port(settings.host) : settings.port;
  if (port_ < 0 || (settings.port != 0 && !http_->bind_to_port(settings.host, settings.port)))
    throw std::runtime_error("--http-port: cannot listen on " + settings.host + ":" + std::to_string(settings.port));
  thread_ = std::thread([this] { http_->listen_after_bind(); });
}

WebServer::~WebServer() {
  link_.close();  // the loop has stopped, or soon will: nothing waits for its answers
  hub_.close();  // the event streams end, freeing their threads
  http_->stop();
  thread_.join();
}

void WebServer::routes() {
  httplib::Server& s = *http_;
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (req.path == "/login" || auth_.allows(req.get_header_value("Authorization"), req.get_header_value("Cookie")))
      return httplib::Server::HandlerResponse::Unhandled;
    res.set_header("WWW-Authenticate", "Bearer");
    if (req.path.rfind("/api/", 0) == 0) {
      sendError(res, 401, "this monitor needs its token: \"Authorization: Bearer TOKEN\", or open /login?token=TOKEN");
    } else {
      res.status = 401;
      res.set_content("<!doctype html><title>ribfarm</title><p>This monitor needs its token: open "
                      "<code>/login?token=TOKEN</code> once (the token is in the coordinator's --http-token-file).",
                      "text/html; charset=utf-8");
    }
    return httplib::Server::HandlerResponse::Handled;
  });

  s.Get("/login", [this](const httplib::Request& req, httplib::Response& res) {
    if (!auth_.matches(req.get_param_value("token"))) {
      sendError(res, 401, "wrong token");
      return;
    }
    if (auth_.required()) res.set_header("Set-Cookie", auth_.cookie(tls_));
    res.set_redirect("/", 303);
  });

  for (const StaticFile& f : staticFiles())
    s.Get(std::string(f.path), [&f](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      res.set_header("Content-Security-Policy", "default-src 'self'; img-src 'self' data:; object-src 'none'");
      res.set_header("X-Content-Type-Options", "nosniff");
      res.set_content(std::string(f.body), std::string(f.type).c_str());
    });

  s.Get("/api/v1/jobs", [this](const httplib::Request&, httplib::Response& res) {
    v1::Envelope ask;
    ask.mutable_status();
    auto answer = askLoop(link_, ask, res, v1::Envelope::kJobs);
    if (!answer) return;
    json jobs = json::array();
    for (const v1::JobStatus& j : answer->jobs().jobs()) jobs.push_back(jobJson(j));
    sendJson(res, 200, {{"jobs", std::move(jobs)}});
  });

  s.Get(R"(/api/v1/jobs/(\d+))", [this](const httplib::Request& req, httplib::Response& res) {
    if (auto job = oneJob(link_, idOf(req.matches[1]), true, res)) sendJson(res, 200, jobDetailJson(*job));
  });

  s.Get(R"(/api/v1/jobs/(\d+)/log)", [this](const httplib::Request& req, httplib::Response& res) {
    if (auto job = oneJob(link_, idOf(req.matches[1]), false, res)) sendJson(res, 200, jobLogJson(*job));
  });

  s.Get(R"(/api/v1/jobs/(\d+)/frames/(-?\d+)/thumbnail)", [this](const httplib::Request& req, httplib::Response& res) {
    auto job = oneJob(link_, idOf(req.matches[1]), false, res);
    if (!job) return;
    const std::string number = req.matches[2];
    for (const v1::FrameStatus& f : job->frames()) {
      if (std::to_string(f.number()) != number) continue;
      if (f.state() != "done" || f.files().empty()) return sendError(res, 404, "frame " + number + " is not written");
      std::string why;
      auto png = thumbnails_.of(f.files(0), why);
      if (!png) return sendError(res, 500, why);
      res.set_header("Cache-Control", "private, max-age=3600");
      return res.set_content(std::move(*png), "image/png");
    }
    sendError(res, 404, "job " + std::to_string(job->job_id()) + " has no frame " + number);
  });

  s.Get("/api/v1/workers", [this](const httplib::Request&, httplib::Response& res) {
    v1::Envelope ask;
    ask.mutable_list_workers();
    auto answer = askLoop(link_, ask, res, v1::Envelope::kWorkers);
    if (!answer) return;
    json workers = json::array();
    for (const v1::WorkerInfo& w : answer->workers().workers()) workers.push_back(workerJson(w));
    sendJson(res, 200, {{"workers", std::move(workers)}});
  });

  s.Post(R"(/api/v1/jobs/(\d+)/([a-z]+))", [this](const httplib::Request& req, httplib::Response& res) {
    const uint64_t id = idOf(req.matches[1]);
    auto parsed = parseAction(id, req.matches[2], req.body);
    if (auto* error = std::get_if<std::string>(&parsed)) return sendError(res, 400, *error);
    v1::Envelope ask;
    *ask.mutable_control() = std::get<v1::JobControl>(parsed);
    auto answer = askLoop(link_, ask, res, v1::Envelope::kReply);
    if (!answer) return;
    const v1::Reply& r = answer->reply();
    if (r.ok()) return sendJson(res, 200, {{"ok", true}, {"job", id}});
    const bool missing = r.error().rfind("no job", 0) == 0 || r.error().find(" has no frame ") != std::string::npos;
    sendError(res, missing ? 404 : 409, r.error());
  });

  s.Get("/api/v1/events", [this](const httplib::Request& req, httplib::Response& res) {
    if (streams_.fetch_add(1) >= kMaxStreams) {
      streams_.fetch_sub(1);
      return sendError(res, 503, "too many event streams open (" + std::to_string(kMaxStreams) + ")");
    }
    sampler_.watching(+1);
    // Last-Event-ID: a reconnecting page's last event; otherwise it starts from now.
    const std::string resumeFrom = req.get_header_value("Last-Event-ID");
    const uint64_t start = resumeFrom.empty() ? hub_.lastId() : idOf(resumeFrom);
    res.set_header("Cache-Control", "no-cache");
    res.set_header("X-Accel-Buffering", "no");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, last = start, first = true](size_t, httplib::DataSink& sink) mutable {
          if (first) {
            first = false;
            const std::string hello = "retry: 2000\n: ribfarm events\n\n";
            return sink.write(hello.data(), hello.size());
          }
          std::vector<Event> events = hub_.after(last, std::chrono::seconds(15));
          if (hub_.closed()) return false;
          std::string text = events.empty() ? std::string(": keep-alive\n\n") : std::string();
          for (const Event& e : events) {
            text += sseText(e);
            last = e.id;
          }
          return sink.write(text.data(), text.size());
        },
        [this](bool) {
          sampler_.watching(-1);
          streams_.fetch_sub(1);
        });
  });
}

}  // namespace ribfarm::web
