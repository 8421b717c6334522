#include "guarded_server.hpp"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include <nlohmann/json.hpp>

#include "access_log.hpp"
#include "buffered_socket_stream.hpp"

namespace swingfree::server {

namespace {

// Bytes read from a socket per recv, and how far past its framed request a connection's buffer
// may grow (the start of a pipelined next request).
constexpr std::size_t kReadChunkBytes = 64 << 10;
constexpr int kReadChunksPerTurn = 1;
// How long a refused connection's remaining bytes are read and dropped before it is closed, so
// the client reads the refusal instead of a connection reset.
constexpr auto kDrainTime = std::chrono::milliseconds(1000);

// How much lower the bulk lane's threads are scheduled (nice levels).
constexpr int kBulkNiceIncrement = 10;

// Runs each accepted connection's task on the listener thread: it only hands the socket over.
class InlineTaskQueue : public httplib::TaskQueue {
 public:
  void enqueue(std::function<void()> fn) override { fn(); }
  void shutdown() override {}
};

const char* reason_phrase(int status) {
  switch (status) {
    case 400: return "Bad Request";
    case 408: return "Request Timeout";
    case 411: return "Length Required";
    case 413: return "Payload Too Large";
    case 414: return "URI Too Long";
    case 431: return "Request Header Fields Too Large";
    case 503: return "Service Unavailable";
  }
  return "Error";
}

// A complete refusal: the usual JSON error body, Connection: close.
std::string refusal_text(int status, const std::string& code, const std::string& message,
                         const std::string& request_id) {
  const std::string body =
      nlohmann::json{{"error", {{"code", code}, {"message", message}, {"path", ""}}}}.dump();
  std::string text = "HTTP/1.1 " + std::to_string(status) + " " + reason_phrase(status) + "\r\n";
  text += "Content-Type: application/json\r\nConnection: close\r\n";
  if (status == 503) text += "Retry-After: 1\r\n";
  text += "X-Request-Id: " + request_id + "\r\n";
  text += "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  return text;
}

// Sends what the socket takes now; a refusal is small enough for any send buffer.
void send_now(int fd, const std::string& text) {
  ssize_t n = 0;
  do {
    n = ::send(fd, text.data(), text.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  } while (n < 0 && errno == EINTR);
}

void refuse_and_log(int fd, int status, const std::string& code, const std::string& message) {
  const std::string id = new_request_id();
  const std::string text = refusal_text(status, code, message, id);
  send_now(fd, text);
  log_access({id, remote_address(fd), "", "", status, text.size(), 0.0});
}

}  // namespace

GuardedServer::GuardedServer(const ConnectionLimits& limits)
    : limits_(limits), wake_fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  if (wake_fd_ < 0) throw std::runtime_error("eventfd failed");
  new_task_queue = [] { return new InlineTaskQueue; };
  set_keep_alive_max_count(limits_.keep_alive_max_requests);
  set_keep_alive_timeout(std::max<time_t>(1, limits_.keep_alive_timeout.count() / 1000));
  poller_ = std::thread([this] { poll_loop(); });
  start_lane(lane_, limits_.http_threads, 0);
  start_lane(bulk_lane_, limits_.bulk_threads, kBulkNiceIncrement);
}

void GuardedServer::start_lane(Lane& lane, std::size_t threads, int nice_increment) {
  for (std::size_t i = 0; i < threads; ++i) {
    lane.threads.emplace_back([this, &lane, nice_increment] {
      if (nice_increment != 0) {
        const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
        ::setpriority(PRIO_PROCESS, tid, ::getpriority(PRIO_PROCESS, tid) + nice_increment);
      }
      work_loop(lane);
    });
  }
}

void GuardedServer::stop_lane(Lane& lane) {
  {
    std::lock_guard<std::mutex> lock(lane.mutex);
    lane.stopping = true;
  }
  lane.ready.notify_all();
  for (std::thread& t : lane.threads) t.join();
}

GuardedServer::~GuardedServer() {
  shut_down();
  ::close(wake_fd_);
}

void GuardedServer::widen_backlog(int backlog) { ::listen(svr_sock_, backlog); }

void GuardedServer::shut_down() {
  if (shut_down_) return;
  shut_down_ = true;
  stopping_ = true;
  wake_poller();
  poller_.join();
  stop_lane(lane_);
  stop_lane(bulk_lane_);
  // Connections handed back by the last workers after the poller ended.
  for (Connection& c : inbox_) close_connection(c.fd);
  inbox_.clear();
}

bool GuardedServer::process_and_close_socket(socket_t sock) {
  if (stopping_ || open_.load() >= limits_.max_connections) {
    refuse_and_log(sock, 503, "too_many_connections",
                   "the server has " + std::to_string(limits_.max_connections) +
                       " connections open; retry later");
    ::close(sock);
    return false;
  }
  ++open_;
  // Small answers go out at once: Nagle's algorithm and delayed ACKs would add ~40 ms.
  const int one = 1;
  ::setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  Connection conn;
  conn.fd = sock;
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    inbox_.push_back(std::move(conn));
  }
  wake_poller();
  return true;
}

void GuardedServer::wake_poller() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);
}

void GuardedServer::close_connection(int fd) {
  ::shutdown(fd, SHUT_RDWR);
  ::close(fd);
  --open_;
}

void GuardedServer::poll_loop() {
  std::vector<pollfd> fds;
  while (!stopping_) {
    std::vector<Connection> arrived;
    {
      std::lock_guard<std::mutex> lock(inbox_mutex_);
      arrived.swap(inbox_);
    }
    auto now = Clock::now();
    for (Connection& c : arrived) admit(std::move(c), now);

    // Requests that waited for body budget, oldest first, as far as the budget goes.
    while (!budget_queue_.empty()) {
      const auto it = connections_.find(budget_queue_.front());
      if (it == connections_.end() || it->second.phase != Phase::waiting_for_budget) {
        budget_queue_.pop_front();
        continue;
      }
      if (!reserve_body(it->second, now)) break;
      budget_queue_.pop_front();
      if (!advance(it->second, now)) connections_.erase(it);
    }

    fds.clear();
    fds.push_back({wake_fd_, POLLIN, 0});
    auto next_deadline = now + std::chrono::seconds(1);
    for (const auto& [fd, c] : connections_) {
      const short events = c.phase == Phase::waiting_for_budget ? 0 : POLLIN;
      fds.push_back({fd, events, 0});
      next_deadline = std::min(next_deadline, c.deadline);
    }
    const auto wait_ms = std::chrono::ceil<std::chrono::milliseconds>(next_deadline - now);
    const int ready = ::poll(fds.data(), fds.size(), static_cast<int>(std::max<long>(0, wait_ms.count())));
    if (ready < 0 && errno != EINTR) break;
    if (fds[0].revents != 0) {
      std::uint64_t count = 0;
      [[maybe_unused]] const ssize_t n = ::read(wake_fd_, &count, sizeof count);
    }
    now = Clock::now();
    for (std::size_t i = 1; i < fds.size(); ++i) {
      const auto it = connections_.find(fds[i].fd);
      if (it == connections_.end()) continue;
      Connection& c = it->second;
      bool keep = true;
      if (fds[i].revents != 0) {
        read_available(c);
        keep = advance(c, now);
      }
      if (keep && c.deadline <= now) {
        expire(c, now);
        keep = false;
      }
      if (!keep) connections_.erase(it);
    }
  }
  for (auto& [fd, c] : connections_) {
    buffered_body_bytes_ -= c.reserved;
    close_connection(fd);
  }
  connections_.clear();
}

void GuardedServer::admit(Connection conn, Clock::time_point now) {
  conn.phase = Phase::idle;
  conn.deadline = now + limits_.keep_alive_timeout;
  const int fd = conn.fd;
  auto [it, inserted] = connections_.emplace(fd, std::move(conn));
  // A kept-alive connection may bring the start of its next request with it.
  if (!it->second.buffer.empty() && !advance(it->second, now)) connections_.erase(it);
}

void GuardedServer::read_available(Connection& conn) {
  const std::size_t limit =
      conn.phase == Phase::body
          ? conn.framing.header_bytes + conn.framing.body_bytes + kReadChunkBytes
          : limits_.framing.max_header_bytes + kReadChunkBytes;
  char chunk[kReadChunkBytes];
  // A few chunks per turn: a fast sender must not keep the poller from everyone else.
  for (int turn = 0; turn < kReadChunksPerTurn; ++turn) {
    const bool discard = conn.phase == Phase::draining;
    if (!discard && conn.buffer.size() >= limit) return;
    const std::size_t want = discard ? sizeof chunk : std::min(sizeof chunk, limit - conn.buffer.size());
    const ssize_t n = ::recv(conn.fd, chunk, want, MSG_DONTWAIT);
    if (n > 0) {
      if (!discard) conn.buffer.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) conn.peer_closed = true;
    return;
  }
}

bool GuardedServer::advance(Connection& conn, Clock::time_point now) {
  if (conn.phase == Phase::draining) {
    if (!conn.peer_closed) return true;
    close_connection(conn.fd);
    return false;
  }
  if (conn.phase == Phase::idle && !conn.buffer.empty()) {
    conn.phase = Phase::header;
    conn.deadline = now + limits_.header_timeout;
  }
  if (conn.phase == Phase::header) {
    Framing f = frame_request(conn.buffer, limits_.framing);
    if (f.state == Framing::State::refused) {
      refuse(conn, f.status, f.code, f.message, now);
      return true;
    }
    if (f.state == Framing::State::framed) {
      if (f.expects_continue) {
        // The front answers "Expect: 100-continue" itself, so the handler must not see it.
        const std::size_t before = conn.buffer.size();
        conn.buffer = without_expect_header(conn.buffer, f.header_bytes);
        f.header_bytes -= before - conn.buffer.size();
      }
      conn.framing = f;
      // The whole request, in one allocation rather than one per doubling.
      conn.buffer.reserve(f.header_bytes + f.body_bytes);
      conn.phase = Phase::waiting_for_budget;
      conn.deadline = now + limits_.body_timeout;
      if (!reserve_body(conn, now)) budget_queue_.push_back(conn.fd);
    }
  }
  if (conn.phase == Phase::body &&
      conn.buffer.size() >= conn.framing.header_bytes + conn.framing.body_bytes) {
    Lane& lane = conn.framing.body_bytes > limits_.bulk_body_bytes ? bulk_lane_ : lane_;
    {
      std::lock_guard<std::mutex> lock(lane.mutex);
      lane.requests.push_back(std::move(conn));
    }
    lane.ready.notify_one();
    return false;
  }
  if (conn.peer_closed) {
    buffered_body_bytes_ -= conn.reserved;
    close_connection(conn.fd);
    return false;
  }
  return true;
}

bool GuardedServer::reserve_body(Connection& conn, Clock::time_point now) {
  const std::size_t body = conn.framing.body_bytes;
  if (body > 0 && buffered_body_bytes_.load() + body > limits_.max_buffered_body_bytes) return false;
  buffered_body_bytes_ += body;
  conn.reserved = body;
  conn.phase = Phase::body;
  conn.deadline = now + limits_.body_timeout;
  if (conn.framing.expects_continue &&
      conn.buffer.size() < conn.framing.header_bytes + conn.framing.body_bytes) {
    send_now(conn.fd, "HTTP/1.1 100 Continue\r\n\r\n");
  }
  return true;
}

void GuardedServer::refuse(Connection& conn, int status, const std::string& code,
                           const std::string& message, Clock::time_point now) {
  refuse_and_log(conn.fd, status, code, message);
  buffered_body_bytes_ -= conn.reserved;
  conn.reserved = 0;
  conn.buffer.clear();
  conn.buffer.shrink_to_fit();
  ::shutdown(conn.fd, SHUT_WR);
  conn.phase = Phase::draining;
  conn.deadline = now + kDrainTime;
}

void GuardedServer::expire(Connection& conn, Clock::time_point now) {
  if (conn.phase == Phase::idle || conn.phase == Phase::draining) {
    close_connection(conn.fd);
    return;
  }
  refuse(conn, 408, "request_timeout",
         conn.phase == Phase::header ? "the request headers did not arrive in time"
                                     : "the request body did not arrive in time",
         now);
  // The refusal is sent; nothing more is read from a client this slow.
  close_connection(conn.fd);
}

void GuardedServer::work_loop(Lane& lane) {
  for (;;) {
    Connection conn;
    {
      std::unique_lock<std::mutex> lock(lane.mutex);
      lane.ready.wait(lock, [&lane] { return !lane.requests.empty() || lane.stopping; });
      if (lane.requests.empty()) return;
      conn = std::move(lane.requests.front());
      lane.requests.pop_front();
    }
    serve(std::move(conn));
  }
}

void GuardedServer::serve(Connection conn) {
  // The framed request goes to httplib; what follows it starts the next one. A handler that
  // answers without reading the body (401, preflight) leaves no bytes behind this way.
  const std::size_t request_bytes = conn.framing.header_bytes + conn.framing.body_bytes;
  std::string next_request = conn.buffer.substr(request_bytes);
  conn.buffer.resize(request_bytes);
  // The whole request is in the buffer: a read past it (a length httplib reads differently)
  // fails at once instead of holding the worker.
  BufferedSocketStream stream(conn.fd, std::move(conn.buffer), std::chrono::milliseconds(0),
                              limits_.write_timeout);
  const bool last = stopping_ || conn.served + 1 >= limits_.keep_alive_max_requests;
  bool closed = false;
  const bool ok = process_request(stream, last, closed, [](httplib::Request& req) {
    mark_request_start();
    // Every request carries an id from here on: the client's when it is fit to echo, else new.
    const std::string sent = req.get_header_value("X-Request-Id");
    if (!acceptable_request_id(sent)) {
      req.headers.erase("X-Request-Id");
      req.set_header("X-Request-Id", new_request_id());
    }
  });
  buffered_body_bytes_ -= conn.reserved;
  if (!ok || closed || last || stopping_) {
    close_connection(conn.fd);
  } else {
    Connection next;
    next.fd = conn.fd;
    next.buffer = std::move(next_request);
    next.served = conn.served + 1;
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    inbox_.push_back(std::move(next));
  }
  // Budget freed or a connection returned: either may let the poller move on.
  wake_poller();
}

}  // namespace swingfree::server
