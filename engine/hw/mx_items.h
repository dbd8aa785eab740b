#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dyret::hw::mx {

// The control tables of the MX-106(2.0) and MX-64(2.0) item by item, as the ROBOTIS e-Manual
// gives them (pages mx-106-2 and mx-64-2: address, size, access, initial value; the value
// ranges from the item descriptions). What the emulated servo stores and checks.

enum class Area { kEeprom, kRam };
enum class Access { kRead, kReadWrite };

struct Item {
  std::uint16_t address{0};
  std::uint8_t size{1};
  std::string name;
  Access access{Access::kReadWrite};
  Area area{Area::kRam};
  std::int64_t initial{0};  ///< at power-up (for "-" items in the manual: what the servo measures)
  std::int64_t min{0};
  std::int64_t max{0};
  bool is_signed{false};
};

struct ModelTable {
  std::uint16_t model_number{0};
  std::string model_name;
  std::vector<Item> items;  ///< by address
  std::uint16_t size{0};    ///< one past the last address
};

const ModelTable& mx106Table();
const ModelTable& mx64Table();
/// nullptr for another model number.
const ModelTable* tableForModel(std::uint16_t model_number);

/// The item that holds `address` (its first byte or a later one), or nullptr in a gap.
const Item* itemHolding(const ModelTable& table, std::uint16_t address);

/// Indirect Address n (1..56) and Indirect Data n: where they sit in the table.
std::uint16_t indirectAddressOf(int n);
std::uint16_t indirectDataOf(int n);
/// 1..56 when `address` is an Indirect Data byte, else 0.
int indirectDataIndex(std::uint16_t address);

}  // namespace dyret::hw::mx
