// Load of live sessions on a running swingfree-server: N sessions, each on its own keep-alive
// connection, advancing by 1/hz s at hz ticks per second of wall time, as a trainee's browser
// does. Prints the round-trip percentiles and how many ticks and sessions fell behind (a tick
// whose answer came after the next tick was due). Run by scripts/bench_sessions.sh.
#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  int port{8080};
  int sessions{50};
  double hz{50.0};
  double seconds{10.0};
  bool in_phase{false};
};

struct SessionResult {
  std::vector<double> rtt_ms;
  int late_ticks{0};    // the answer came after the next tick was due
  int slow_answers{0};  // of those, the round trip alone took longer than a period
  double max_wake_lag_ms{0.0};  // the client's own lateness in sending (its scheduling)
  int errors{0};
  double simulated_s{0.0};
};

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: session_load [--port N] [--sessions N] [--hz HZ] [--seconds S] [--in-phase]\n");
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--in-phase") {
      o.in_phase = true;
      continue;
    }
    if (i + 1 >= argc) usage();
    const double v = std::atof(argv[++i]);
    if (flag == "--port") o.port = static_cast<int>(v);
    else if (flag == "--sessions") o.sessions = static_cast<int>(v);
    else if (flag == "--hz") o.hz = v;
    else if (flag == "--seconds") o.seconds = v;
    else usage();
  }
  return o;
}

// One trainee: creates its session, then drives it tick by tick until the wall-clock end.
void drive(const Options& o, int index, Clock::time_point start, SessionResult& out) {
  httplib::Client client("127.0.0.1", o.port);
  client.set_keep_alive(true);
  client.set_tcp_nodelay(true);
  const auto created = client.Post("/v1/sessions", R"({"start":{"slew":0,"luff":60,"hoist":1}})",
                                   "application/json");
  if (!created || created->status != 201) {
    ++out.errors;
    return;
  }
  const std::string id = nlohmann::json::parse(created->body)["id"];
  const std::string path = "/v1/sessions/" + id + "/advance";
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.hz));
  const int ticks = static_cast<int>(std::lround(o.seconds * o.hz));
  char body[160];
  for (int k = 0; k < ticks; ++k) {
    // Independent trainees tick out of phase: session i is i/N of a period late (--in-phase:
    // all at once, the worst case).
    const auto due = start + k * period + (o.in_phase ? Clock::duration(0) : index * period / o.sessions);
    std::this_thread::sleep_until(due);
    // A slowly changing stick: each session its own phase.
    const double slew = 10.0 * std::sin(0.5 * k / o.hz + index);
    std::snprintf(body, sizeof body, R"({"duration_s":%.17g,"slew_rate":%.6f,"luff_rate":%.6f})",
                  1.0 / o.hz, slew, 0.5 * slew);
    const auto sent = Clock::now();
    const auto res = client.Post(path, body, "application/json");
    const auto back = Clock::now();
    if (!res || res->status != 200) {
      ++out.errors;
      continue;
    }
    out.rtt_ms.push_back(std::chrono::duration<double, std::milli>(back - sent).count());
    if (back > due + period) ++out.late_ticks;
    if (back - sent > period) ++out.slow_answers;
    out.max_wake_lag_ms =
        std::max(out.max_wake_lag_ms, std::chrono::duration<double, std::milli>(sent - due).count());
    if (k + 1 == ticks) out.simulated_s = nlohmann::json::parse(res->body)["state"]["t"];
  }
  client.Delete("/v1/sessions/" + id);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * v.size())) - 1);
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::vector<SessionResult> results(static_cast<std::size_t>(o.sessions));
  std::vector<std::thread> threads;
  // Every session starts its ticks at the same instant, the worst case for the server.
  const auto start = Clock::now() + std::chrono::milliseconds(500);
  for (int i = 0; i < o.sessions; ++i) {
    threads.emplace_back(drive, std::cref(o), i, start, std::ref(results[static_cast<std::size_t>(i)]));
  }
  for (auto& t : threads) t.join();

  std::vector<double> all;
  int late = 0, slow = 0, behind = 0, errors = 0;
  double wake_lag_ms = 0.0;
  double least_simulated = INFINITY;
  for (const SessionResult& r : results) {
    all.insert(all.end(), r.rtt_ms.begin(), r.rtt_ms.end());
    late += r.late_ticks;
    slow += r.slow_answers;
    wake_lag_ms = std::max(wake_lag_ms, r.max_wake_lag_ms);
    behind += r.late_ticks > 0 || r.errors > 0;
    errors += r.errors;
    least_simulated = std::min(least_simulated, r.simulated_s);
  }
  std::printf("sessions %d at %.0f Hz for %.1f s (%s): %zu advances, %d errors\n", o.sessions,
              o.hz, o.seconds, o.in_phase ? "ticks in phase" : "ticks spread over the period",
              all.size(), errors);
  std::printf("round trip ms: p50 %.2f  p90 %.2f  p99 %.2f  max %.2f\n", percentile(all, 0.5),
              percentile(all, 0.9), percentile(all, 0.99), percentile(all, 1.0));
  std::printf("late ticks (answer after the next tick was due): %d, of which round trip > period: %d;"
              " sessions with a late tick: %d; client wake-up lag max %.2f ms\n",
              late, slow, behind, wake_lag_ms);
  std::printf("least simulated time of a session: %.2f s (wall %.2f s)\n", least_simulated,
              o.seconds);
  return errors == 0 ? 0 : 1;
}
