// `swingfree request` and `swingfree job`: the remote side of the CLI. `request` submits an
// optimization request to a running swingfree-server and, with --wait, follows its job to the
// end; `job` shows or cancels one job.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "cli_args.hpp"
#include "cli_io.hpp"
#include "progress_line.hpp"
#include "service_client.hpp"
#include "subcommands.hpp"

namespace swingfree::cli {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr double kPollInterval_s = 0.5;

OptionSpec server_option() {
  return {"server", "URL",
          "service base URL; default $SWINGFREE_SERVER, else http://127.0.0.1:8080"};
}

std::string server_url(const ParsedArgs& args) {
  if (auto url = args.get("server")) return *url;
  if (const char* env = std::getenv("SWINGFREE_SERVER")) return env;
  return "http://127.0.0.1:8080";
}

const CommandSpec& request_spec() {
  static const CommandSpec spec{
      "request",
      "Submit an optimization request to a swingfree-server; print or save the maneuver.",
      {
          server_option(),
          {"request", "FILE", "optimization request JSON (docs/optimizer.md)", true},
          {"wait", "", "follow the job until it ends (progress on stderr); without it a queued "
                       "job is printed and the command returns at once"},
          {"timeout", "S", "with --wait: give up after S seconds (the job goes on); default 600"},
          {"out", "FILE", "maneuver JSON (or the job JSON) to write, '-' for stdout; default -"},
          {"commands-csv", "FILE", "also write the maneuver's command history CSV"},
      },
      "A cached maneuver is answered at once. A full queue (503) is retried after the\n"
      "service's Retry-After while --wait's time lasts. Exit codes: 0 ok, 2 the service\n"
      "rejected the request (its message names the field), 1 unreachable service, failed or\n"
      "cancelled job, or timeout.\n\n"
      "Example:\n"
      "  swingfree request --request examples/paper_request.json --wait --out maneuver.json\n"};
  return spec;
}

const CommandSpec& job_spec() {
  static const CommandSpec spec{
      "job",
      "Show (or cancel) one job of a swingfree-server.",
      {
          server_option(),
          {"id", "N", "the job id", true},
          {"cancel", "", "cancel the job instead of showing it"},
      },
      "Prints the job JSON: state (queued, running, done, failed, cancelled), progress,\n"
      "evaluations and, when done, the maneuver URL.\n"};
  return spec;
}

// A job state's place in the lifecycle (queued, running, then an end state).
long state_rank(const std::string& state) {
  static const char* const kStates[] = {"queued", "running", "done", "failed", "cancelled"};
  for (long i = 0; i < 5; ++i) {
    if (state == kStates[i]) return i;
  }
  return 5;
}

void sleep_s(double seconds) {
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

// Submits, retrying a full queue while the deadline allows.
ServiceReply submit(ServiceClient& client, const std::string& body, bool wait,
                    Clock::time_point deadline) {
  while (true) {
    ServiceReply reply = client.post_json("/v1/maneuvers", body);
    if (reply.status != 503 || !wait) return reply;
    const double pause_s = std::clamp(reply.retry_after_s, 1.0, 30.0);
    if (Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(pause_s)) > deadline) {
      return reply;
    }
    std::fprintf(stderr, "queue full; retrying in %.0f s\n", pause_s);
    sleep_s(pause_s);
  }
}

// Polls the job until it ends or the deadline passes; returns its last state.
json follow(ServiceClient& client, json job, Clock::time_point deadline) {
  ProgressLine progress;
  const std::string url = job.value("url", "");
  while (true) {
    const std::string state = job.value("state", "");
    const double fraction = job.value("progress", 0.0);
    char text[160];
    std::snprintf(text, sizeof text, "job %lld: %s %3.0f %% (%ld evaluations)",
                  static_cast<long long>(job.value("id", 0LL)), state.c_str(), 100.0 * fraction,
                  job.value("evaluations", 0L));
    // A new state or another tenth of the work is a milestone.
    progress.show(text, state_rank(state) * 100 + static_cast<long>(fraction * 10.0));
    if (state == "done" || state == "failed" || state == "cancelled") break;
    if (Clock::now() >= deadline) {
      progress.finish();
      throw std::runtime_error("timed out waiting for job " + url + " (it goes on running)");
    }
    sleep_s(kPollInterval_s);
    job = ServiceClient::expect_json(client.get(url), "polling " + url);
  }
  progress.finish();
  return job;
}

}  // namespace

int run_request(std::span<const std::string> argv) {
  const ParsedArgs args = parse_args(request_spec(), argv);
  if (args.help_requested()) {
    std::cout << help_text(request_spec());
    return 0;
  }
  const std::string body = read_text_file(*args.get("request"), "--request");
  const bool wait = args.has("wait");
  const double timeout_s = args.has("timeout") ? parse_number(*args.get("timeout"), "--timeout")
                                               : 600.0;
  const std::string out = args.get("out").value_or("-");
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(std::max(0.0, timeout_s)));

  ServiceClient client(server_url(args), "--server");
  const ServiceReply submitted = submit(client, body, wait, deadline);
  json answer = ServiceClient::expect_json(submitted, "submitting " + *args.get("request"));

  if (submitted.status == 202) {
    if (!wait) {
      std::fprintf(stderr, "queued as %s\n", answer.value("url", "").c_str());
      write_output(out, "--out", [&](std::ostream& o) { o << answer.dump(2) << "\n"; });
      return 0;
    }
    const json job = follow(client, answer, deadline);
    const std::string state = job.value("state", "");
    if (state != "done") {
      throw std::runtime_error("job " + job.value("url", "") + " " + state + ": " +
                               job.value("error", "no reason given"));
    }
    const std::string url = job.value("maneuver_url", "");
    answer = ServiceClient::expect_json(client.get(url), "fetching " + url);
  }

  write_output(out, "--out", [&](std::ostream& o) { o << answer.dump(2) << "\n"; });
  if (auto csv_file = args.get("commands-csv")) {
    const std::string url = answer.value("url", "") + "?format=csv";
    const ServiceReply csv = client.get(url, "text/csv");
    ServiceClient::expect_success(csv, "fetching " + url);
    write_output(*csv_file, "--commands-csv", [&](std::ostream& o) { o << csv.body; });
  }
  return 0;
}

int run_job(std::span<const std::string> argv) {
  const ParsedArgs args = parse_args(job_spec(), argv);
  if (args.help_requested()) {
    std::cout << help_text(job_spec());
    return 0;
  }
  const double id = parse_number(*args.get("id"), "--id");
  if (id < 1 || id != std::floor(id)) {
    throw api::InputError(api::error_code::invalid_option, "must be a positive whole number",
                          "--id");
  }
  ServiceClient client(server_url(args), "--server");
  const std::string url = "/v1/jobs/" + std::to_string(static_cast<long long>(id));
  const ServiceReply reply = args.has("cancel") ? client.del(url) : client.get(url);
  std::cout << ServiceClient::expect_json(reply, url).dump(2) << "\n";
  return 0;
}

}  // namespace swingfree::cli
