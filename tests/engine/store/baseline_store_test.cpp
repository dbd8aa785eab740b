#include "engine/store/baseline_store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>

#include "engine/core/error.h"
#include "tests/support/test_paths.h"

namespace dyret {
namespace {

BaselineManifest threeBoxes() {
  return {"dyret-2019", "final", {"concrete", "sand", "gravel"}, 3, 0.25};
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const StoreError& e) {
    return e.what();
  }
  return "";
}

TEST(BaselineStore, WalksAreKeptAndTheSameBaselineResumes) {
  const auto dir = test::scratchDir("baseline-store");
  const auto path = dir / "base.db";
  {
    auto store = BaselineStore::createOrResume(path, threeBoxes());
    store->add({7, "sand", 2, "ok", 2.1, 14.5, 40.2, 131.0});
    store->add({24, "gravel", 1, "fell", 0.0, std::nullopt, 0.0, 0.0});
  }
  auto resumed = BaselineStore::createOrResume(path, threeBoxes());
  const auto walks = resumed->walks();
  ASSERT_EQ(walks.size(), 2U);
  EXPECT_EQ(walks[0].surface, "gravel");  // ordered by surface, cell, seed
  EXPECT_FALSE(walks[0].cost_of_transport);
  EXPECT_EQ(walks[1].cell, 7);
  EXPECT_EQ(*walks[1].cost_of_transport, 14.5);
  EXPECT_EQ(walks[1].hardness, 131.0);
  EXPECT_EQ(BaselineStore::open(path)->manifest(), threeBoxes());
  // A walk written again replaces the old one (a resumed walk in flight).
  resumed->add({7, "sand", 2, "ok", 2.2, 14.0, 40.0, 130.0});
  EXPECT_EQ(resumed->walks().size(), 2U);
}

TEST(BaselineStore, ABaselineOfSomethingElseIsRefusedAndLeftAlone) {
  const auto dir = test::scratchDir("baseline-store-other");
  const auto path = dir / "base.db";
  BaselineStore::createOrResume(path, threeBoxes())->add({1, "sand", 1, "ok", 2, 10, 30, 120});
  BaselineManifest other = threeBoxes();
  other.seeds = 5;
  EXPECT_NE(
      errorOf([&] { BaselineStore::createOrResume(path, other); }).find("choose another --out"),
      std::string::npos);
  EXPECT_EQ(BaselineStore::open(path)->walks().size(), 1U);
}

TEST(BaselineStore, FilesThatAreNoBaselineNameTheFileAndWhy) {
  const auto dir = test::scratchDir("baseline-store-bad");
  std::ofstream(dir / "text.db") << "format: dyret-experiment/1\n";
  EXPECT_NE(errorOf([&] {
              BaselineStore::open(dir / "text.db");
            }).find("text.db: not a terrain baseline"),
            std::string::npos);
  EXPECT_NE(
      errorOf([&] { BaselineStore::open(dir / "none.db"); }).find("none.db: no such baseline file"),
      std::string::npos);
  // A damaged row (a cell off the grid) is named, and resuming does not write to the file.
  const auto path = dir / "damaged.db";
  BaselineStore::createOrResume(path, threeBoxes())->add({1, "sand", 1, "ok", 2, 10, 30, 120});
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE walks SET cell = 31", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  const auto size = std::filesystem::file_size(path);
  EXPECT_NE(errorOf([&] {
              BaselineStore::createOrResume(path, threeBoxes());
            }).find("table walks: a row of cell 31"),
            std::string::npos);
  EXPECT_EQ(std::filesystem::file_size(path), size);
  // A foreign format in the manifest.
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "UPDATE manifest SET value = 'dyret-run' WHERE key = 'format'", nullptr, nullptr,
               nullptr);
  sqlite3_close(db);
  EXPECT_NE(errorOf([&] { BaselineStore::open(path); }).find("format 'dyret-run'"),
            std::string::npos);
}

}  // namespace
}  // namespace dyret
