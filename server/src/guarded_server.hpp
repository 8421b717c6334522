// The HTTP server with a connection front that slow or idle clients cannot starve.
//
// cpp-httplib gives each accepted connection a worker thread for its whole life, so a few hundred
// connections that send half a request, or stay idle, occupy every worker and /healthz goes
// unanswered. Here one poller thread holds every connection while its request arrives: it reads
// what is there without blocking, frames the request (request_framing.hpp), and hands it to a
// worker only once the headers and the whole body are in memory. A worker therefore never waits
// on a client's bytes; it runs the handler and writes the answer (each write waits at most
// write_timeout), then gives a keep-alive connection back to the poller.
//
// Bounds, each refused with the JSON error body and Connection: close:
//   - max_connections open at once (503 too_many_connections to the next one);
//   - headers within header_timeout of their first byte, the body within body_timeout of the
//     headers (408 request_timeout); an idle keep-alive connection is closed after
//     keep_alive_timeout, and after keep_alive_max_requests requests;
//   - request line, headers and body sizes (414, 431, 413), a body without Content-Length (411);
//   - bodies buffered at once across all connections: max_buffered_body_bytes; a request whose
//     body would exceed it waits, unread, until earlier ones are answered.
// Requests with bodies over bulk_body_bytes (diagnoses, long command histories) are answered by
// their own bulk_threads workers at a lower scheduling priority, so a burst of them cannot take
// the cores from the rest (/healthz, sessions, cache hits).
// Memory held by connections is therefore at most
// max_connections * (max_header_bytes + 64 KiB read slack) + max_buffered_body_bytes.
#pragma once

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "request_framing.hpp"

namespace swingfree::server {

struct ConnectionLimits {
  std::size_t http_threads{64};
  std::size_t max_connections{4096};
  std::chrono::milliseconds header_timeout{10'000};
  std::chrono::milliseconds body_timeout{30'000};
  std::chrono::milliseconds keep_alive_timeout{5'000};
  std::size_t keep_alive_max_requests{1000};
  std::chrono::milliseconds write_timeout{10'000};
  FramingLimits framing;
  std::size_t max_buffered_body_bytes{64 << 20};
  std::size_t bulk_body_bytes{64 << 10};
  std::size_t bulk_threads{2};
};

class GuardedServer : public httplib::Server {
 public:
  explicit GuardedServer(const ConnectionLimits& limits);
  ~GuardedServer() override;
  GuardedServer(const GuardedServer&) = delete;
  GuardedServer& operator=(const GuardedServer&) = delete;

  // After bind_to_port: a listen backlog for bursts of connections (cpp-httplib's is 5).
  void widen_backlog(int backlog);

  // After listen_after_bind returned: closes the waiting connections, lets the workers answer
  // the requests they hold, and joins every thread. Idempotent.
  void shut_down();

 private:
  using Clock = std::chrono::steady_clock;
  enum class Phase { idle, header, body, waiting_for_budget, draining };
  struct Connection {
    int fd{-1};
    std::string buffer;
    Phase phase{Phase::idle};
    Clock::time_point deadline;
    Framing framing;
    std::size_t served{0};      // requests answered on this connection
    std::size_t reserved{0};    // body bytes counted against max_buffered_body_bytes
    bool peer_closed{false};
  };

  // Called on the listener thread for each accepted socket (the task queue runs it inline).
  bool process_and_close_socket(socket_t sock) override;

  void poll_loop();
  void admit(Connection conn, Clock::time_point now);
  void read_available(Connection& conn);
  // Moves conn on after new bytes; false when it left the poller (answered, refused, closed).
  bool advance(Connection& conn, Clock::time_point now);
  bool reserve_body(Connection& conn, Clock::time_point now);
  void refuse(Connection& conn, int status, const std::string& code, const std::string& message,
              Clock::time_point now);
  void expire(Connection& conn, Clock::time_point now);

  // A queue of complete requests and the workers that answer them.
  struct Lane {
    std::mutex mutex;
    std::condition_variable ready;
    std::deque<Connection> requests;
    bool stopping{false};
    std::vector<std::thread> threads;
  };
  // nice_increment lowers the lane's threads' scheduling priority (Linux: per thread).
  void start_lane(Lane& lane, std::size_t threads, int nice_increment);
  void stop_lane(Lane& lane);
  void work_loop(Lane& lane);
  void serve(Connection conn);
  void close_connection(int fd);
  void wake_poller();

  const ConnectionLimits limits_;
  std::atomic<std::size_t> open_{0};
  std::atomic<std::size_t> buffered_body_bytes_{0};
  std::atomic<bool> stopping_{false};
  int wake_fd_{-1};

  // Poller thread only.
  std::unordered_map<int, Connection> connections_;
  std::deque<int> budget_queue_;

  // New and kept-alive connections on their way to the poller.
  std::mutex inbox_mutex_;
  std::vector<Connection> inbox_;

  // Requests with small bodies, and those with bodies over bulk_body_bytes: parsing a large
  // body takes CPU time, so only bulk_threads of them run at once and the rest of the service
  // keeps its share of the cores.
  Lane lane_;
  Lane bulk_lane_;

  std::thread poller_;
  bool shut_down_{false};
};

}  // namespace swingfree::server
