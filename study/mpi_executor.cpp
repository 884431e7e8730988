#include "study/mpi_executor.hpp"

#include <cmath>
#include <cstdlib>
#include <mpi.h>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "study/json_number.hpp"
#include "study/spec_file.hpp"

namespace triaxcal::study {
namespace {

enum Tag : int { kJob = 1, kResult = 2, kCancel = 3, kStop = 4 };

void send_text(const std::string& text, int dest, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

std::string receive_text(int source, int tag, MPI_Status* status_out = nullptr) {
  MPI_Status status;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (status_out) *status_out = status;
  return text;
}

double number(const nlohmann::json& j) { return j.is_null() ? NAN : j.get<double>(); }

std::string encode(const Finished& f) {
  nlohmann::json j;
  j["key"] = f.key;
  j["packing_key"] = f.packing_key;
  j["ok"] = f.ok;
  j["interrupted"] = f.interrupted;
  j["error"] = f.error;
  j["seconds"] = f.seconds;
  j["columns"] = f.outcome.curve.columns;
  nlohmann::json values = nlohmann::json::array();
  for (const auto& col : f.outcome.curve.values) {
    nlohmann::json c = nlohmann::json::array();
    for (double v : col) c.push_back(number_or_null(v));
    values.push_back(c);
  }
  j["values"] = values;
  nlohmann::json responses = nlohmann::json::object();
  for (const auto& [k, v] : f.outcome.responses) responses[k] = number_or_null(v);
  j["responses"] = responses;
  j["wall_seconds"] = f.outcome.wall_seconds;
  j["particle_steps"] = f.outcome.particle_steps;
  j["particles"] = f.outcome.particles;
  if (f.prepared) j["prepared"] = engine::format_packing(*f.prepared);
  return j.dump();
}

Finished decode(const std::string& text) {
  const auto j = nlohmann::json::parse(text);
  Finished f;
  f.key = j["key"];
  f.packing_key = j["packing_key"];
  f.ok = j["ok"];
  f.interrupted = j["interrupted"];
  f.error = j["error"];
  f.seconds = j["seconds"];
  f.outcome.curve.columns = j["columns"].get<std::vector<std::string>>();
  for (const auto& col : j["values"]) {
    std::vector<double> v;
    for (const auto& x : col) v.push_back(number(x));
    f.outcome.curve.values.push_back(std::move(v));
  }
  for (const auto& [k, v] : j["responses"].items()) f.outcome.responses[k] = number(v);
  f.outcome.wall_seconds = j["wall_seconds"];
  f.outcome.particle_steps = j["particle_steps"];
  f.outcome.particles = j["particles"];
  if (j.contains("prepared")) f.prepared = engine::parse_packing(j["prepared"].get<std::string>(), "worker packing");
  return f;
}

}  // namespace

bool launched_by_mpirun() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    const char* v = std::getenv(var);
    if (v && std::atoi(v) > 1) return true;
  }
  return false;
}

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

MpiExecutor::MpiExecutor(const MpiSession& session) : busy_(static_cast<std::size_t>(session.size() - 1), false) {
  if (session.size() < 2) throw std::runtime_error("an MPI study needs at least 2 ranks (1 writer, 1 worker)");
}

MpiExecutor::~MpiExecutor() {
  for (std::size_t w = 0; w < busy_.size(); ++w) send_text("", static_cast<int>(w + 1), kStop);
}

int MpiExecutor::in_flight() const {
  int n = 0;
  for (bool b : busy_) n += b;
  return n;
}

void MpiExecutor::launch(Job job, const std::function<bool()>& cancelled) {
  cancelled_ = cancelled;
  for (std::size_t w = 0; w < busy_.size(); ++w) {
    if (busy_[w]) continue;
    nlohmann::json j;
    j["key"] = job.run.key;
    j["spec"] = canonical_spec_text(job.run.spec);
    if (job.packing) j["packing"] = engine::format_packing(*job.packing);
    send_text(j.dump(), static_cast<int>(w + 1), kJob);
    busy_[w] = true;
    return;
  }
  throw std::logic_error("MpiExecutor::launch with every worker busy");
}

std::vector<Finished> MpiExecutor::wait(std::chrono::milliseconds timeout) {
  std::vector<Finished> out;
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (true) {
    if (cancelled_ && cancelled_() && !cancel_sent_) {
      for (std::size_t w = 0; w < busy_.size(); ++w)
        if (busy_[w]) send_text("", static_cast<int>(w + 1), kCancel);
      cancel_sent_ = true;
    }
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      out.push_back(decode(receive_text(status.MPI_SOURCE, kResult)));
      busy_[static_cast<std::size_t>(status.MPI_SOURCE - 1)] = false;
      continue;
    }
    if (!out.empty() || std::chrono::steady_clock::now() >= until) return out;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void run_mpi_worker(const MpiSession&) {
  while (true) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kStop) {
      receive_text(0, kStop);
      return;
    }
    if (status.MPI_TAG == kCancel) {  // a cancel that crossed a finished run
      receive_text(0, kCancel);
      continue;
    }
    const auto j = nlohmann::json::parse(receive_text(0, kJob));
    Job job;
    job.run.key = j["key"];
    job.run.spec = spec_from_toml(parse_toml_text(j["spec"].get<std::string>(), "job " + job.run.key), "job " + job.run.key);
    if (j.contains("packing")) job.packing = engine::parse_packing(j["packing"].get<std::string>(), "job packing");
    const auto cancelled = [] {
      int flag = 0;
      MPI_Iprobe(0, kCancel, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
      return flag != 0;
    };
    send_text(encode(execute(job, cancelled)), 0, kResult);
  }
}

}  // namespace triaxcal::study
