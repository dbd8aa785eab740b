// engine/store: the P6 baseline data set (`dyret-cli terrain baseline`): one SQLite file of
// walks, each a morphology cell of the 5 × 5 grid on a surface with a seed, with the cost of
// transport measured and the terrain features sensed. Written walk by walk, so a kill loses at
// most the walks in flight and the same command resumes it.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace dyret {

/// What a baseline is of; a file is resumed only with the same.
struct BaselineManifest {
  std::string robot;
  std::string protocol;
  std::vector<std::string> surfaces;
  int seeds{0};
  double frequency_hz{0.0};
  bool operator==(const BaselineManifest&) const = default;
};

struct BaselineWalk {
  int cell{0};  ///< femur index + 5 · tibia index
  std::string surface;
  int seed{0};
  std::string status;  ///< ok, fell, invalid
  double speed_m_per_min{0.0};
  std::optional<double> cost_of_transport;
  double roughness_mse_mm2{0.0};
  double hardness{0.0};
};

class BaselineStore {
 public:
  /// A new file, or the existing one when it is a baseline of the same (to resume it).
  /// @throws StoreError naming the file: not a baseline, damaged, or one of something else
  static std::unique_ptr<BaselineStore> createOrResume(const std::filesystem::path& path,
                                                       const BaselineManifest& manifest);
  /// @throws StoreError naming the file
  static std::unique_ptr<BaselineStore> open(const std::filesystem::path& path);
  ~BaselineStore();
  BaselineStore(const BaselineStore&) = delete;
  BaselineStore& operator=(const BaselineStore&) = delete;

  const BaselineManifest& manifest() const { return manifest_; }
  std::vector<BaselineWalk> walks() const;
  /// One walk, in its own transaction.
  void add(const BaselineWalk& walk);

 private:
  BaselineStore(sqlite3* db, std::filesystem::path path);
  [[noreturn]] void fail(const std::string& what) const;
  void execute(const char* sql) const;
  BaselineManifest readManifest() const;

  sqlite3* db_;
  std::filesystem::path path_;
  BaselineManifest manifest_;
};

}  // namespace dyret
