#include "engine/mpi/evaluation_messages.h"

#include <cstring>
#include <type_traits>

#include "engine/core/error.h"

namespace dyret::mpi {

namespace {

// Sizes are bounded so that a damaged length cannot ask for gigabytes.
constexpr std::uint64_t kMostElements = 1U << 26;

class Writer {
 public:
  template <typename T>
  void value(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void text(const std::string& s) {
    value<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void numbers(const std::vector<double>& v) {
    value<std::uint64_t>(v.size());
    for (double x : v) {
      value(x);
    }
  }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class Reader {
 public:
  Reader(const std::vector<std::uint8_t>& bytes, const char* what) : bytes_(bytes), what_(what) {}

  template <typename T>
  T value(const char* field) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::uint64_t count(const char* field, std::size_t element_size) {
    const auto n = value<std::uint64_t>(field);
    if (n > kMostElements || n * element_size > bytes_.size() - at_) {
      fail(field, "a length of " + std::to_string(n) + " that the message does not hold");
    }
    return n;
  }
  std::string text(const char* field) {
    const std::uint64_t n = count(field, 1);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + at_), n);
    at_ += n;
    return s;
  }
  std::vector<double> numbers(const char* field) {
    std::vector<double> v(count(field, sizeof(double)));
    for (double& x : v) {
      x = value<double>(field);
    }
    return v;
  }
  void end() {
    if (at_ != bytes_.size()) {
      fail("end", std::to_string(bytes_.size() - at_) + " bytes more than the message holds");
    }
  }
  [[noreturn]] void fail(const char* field, const std::string& why) const {
    throw Error(std::string(what_) + " message of " + std::to_string(bytes_.size()) +
                " bytes: " + field + ": " + why);
  }

 private:
  void need(std::size_t n, const char* field) const {
    if (bytes_.size() - at_ < n) {
      fail(field, "the message ends inside it");
    }
  }
  const std::vector<std::uint8_t>& bytes_;
  const char* what_;
  std::size_t at_{0};
};

}  // namespace

std::vector<std::uint8_t> pack(const WorkerSetup& setup) {
  Writer w;
  w.text(setup.config_text);
  w.text(setup.source);
  w.text(setup.robot);
  w.text(setup.calibration_text);
  w.value(setup.seed);
  return w.take();
}

WorkerSetup unpackSetup(const std::vector<std::uint8_t>& bytes) {
  Reader r(bytes, "setup");
  WorkerSetup setup;
  setup.config_text = r.text("config_text");
  setup.source = r.text("source");
  setup.robot = r.text("robot");
  setup.calibration_text = r.text("calibration_text");
  setup.seed = r.value<std::uint64_t>("seed");
  r.end();
  return setup;
}

std::vector<std::uint8_t> pack(const WorkerReady& ready) {
  Writer w;
  w.value(ready.loaded_s);
  w.value(ready.started_s);
  w.value(ready.setup_s);
  w.text(ready.error);
  return w.take();
}

WorkerReady unpackReady(const std::vector<std::uint8_t>& bytes) {
  Reader r(bytes, "ready");
  WorkerReady ready;
  ready.loaded_s = r.value<double>("loaded_s");
  ready.started_s = r.value<double>("started_s");
  ready.setup_s = r.value<double>("setup_s");
  ready.error = r.text("error");
  r.end();
  return ready;
}

std::vector<std::uint8_t> pack(const WorkItem& item) {
  Writer w;
  w.value(item.index);
  w.value(item.request.individual_id);
  w.value<std::int32_t>(item.request.attempt);
  w.value(item.request.noise_seed);
  w.numbers(item.request.genes);
  return w.take();
}

WorkItem unpackItem(const std::vector<std::uint8_t>& bytes) {
  Reader r(bytes, "evaluation request");
  WorkItem item;
  item.index = r.value<std::uint64_t>("index");
  item.request.individual_id = r.value<std::int64_t>("individual_id");
  item.request.attempt = r.value<std::int32_t>("attempt");
  item.request.noise_seed = r.value<std::uint64_t>("noise_seed");
  item.request.genes = r.numbers("genes");
  r.end();
  return item;
}

std::vector<std::uint8_t> pack(const WorkResult& result) {
  Writer w;
  w.value(result.index);
  w.value<std::uint8_t>(result.failed ? 1 : 0);
  if (result.failed) {
    w.text(result.error);
    return w.take();
  }
  const EvaluationOutcome& o = result.outcome;
  w.value<std::int32_t>(static_cast<std::int32_t>(o.status));
  w.text(o.reason);
  w.numbers(o.objectives);
  w.value<std::uint64_t>(o.measurements.size());
  for (const auto& [key, value] : o.measurements) {
    w.text(key);
    w.value(value);
  }
  w.value<std::uint64_t>(o.samples.size());
  for (const SensorSample& s : o.samples) {
    w.value(s);
  }
  w.value(o.wall_s);
  return w.take();
}

WorkResult unpackResult(const std::vector<std::uint8_t>& bytes) {
  Reader r(bytes, "evaluation result");
  WorkResult result;
  result.index = r.value<std::uint64_t>("index");
  const auto failed = r.value<std::uint8_t>("failed");
  if (failed > 1) {
    r.fail("failed", "not 0 or 1");
  }
  result.failed = failed == 1;
  if (result.failed) {
    result.error = r.text("error");
    r.end();
    return result;
  }
  EvaluationOutcome& o = result.outcome;
  const auto status = r.value<std::int32_t>("status");
  if (status < 0 || status > static_cast<std::int32_t>(EvaluationStatus::kInvalid)) {
    r.fail("status", std::to_string(status) + " is not a status");
  }
  o.status = static_cast<EvaluationStatus>(status);
  o.reason = r.text("reason");
  o.objectives = r.numbers("objectives");
  const std::uint64_t measurements = r.count("measurements", 2 * sizeof(std::uint64_t));
  for (std::uint64_t i = 0; i < measurements; ++i) {
    std::string key = r.text("measurement name");
    o.measurements[key] = r.value<double>("measurement value");
  }
  o.samples.resize(r.count("samples", sizeof(SensorSample)));
  for (SensorSample& s : o.samples) {
    s = r.value<SensorSample>("samples");
  }
  o.wall_s = r.value<double>("wall_s");
  r.end();
  return result;
}

}  // namespace dyret::mpi
