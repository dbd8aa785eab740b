#include "engine/hw/mx_items.h"

#include <algorithm>

#include "engine/hw/mx_control_table.h"

namespace dyret::hw::mx {

namespace {

constexpr Access R = Access::kRead;
constexpr Access RW = Access::kReadWrite;
constexpr Area E = Area::kEeprom;
constexpr Area M = Area::kRam;

/// The firmware version the emulated servos report (the manual leaves it to the unit; 44 is an
/// MX(2.0) release with the lowered velocity-limit default).
constexpr std::int64_t kFirmwareVersion = 44;

ModelTable buildTable(std::uint16_t model, const char* name, std::int64_t current_limit,
                      std::int64_t velocity_limit, std::int64_t drive_mode_max) {
  ModelTable t;
  t.model_number = model;
  t.model_name = name;
  t.items = {
      // EEPROM: kept over a reboot; writable only with the torque off.
      {0, 2, "Model Number", R, E, model, 0, 65535, false},
      {2, 4, "Model Information", R, E, 0, 0, 0xFFFFFFFF, false},
      {6, 1, "Firmware Version", R, E, kFirmwareVersion, 0, 255, false},
      {7, 1, "ID", RW, E, 1, 0, 252, false},
      {8, 1, "Baud Rate", RW, E, 1, 0, 7, false},
      {9, 1, "Return Delay Time", RW, E, 250, 0, 254, false},
      {10, 1, "Drive Mode", RW, E, 0, 0, drive_mode_max, false},
      {11, 1, "Operating Mode", RW, E, 3, 0, 16, false},
      {12, 1, "Secondary(Shadow) ID", RW, E, 255, 0, 255, false},
      {13, 1, "Protocol Version", RW, E, 2, 1, 2, false},
      {20, 4, "Homing Offset", RW, E, 0, -1044479, 1044479, true},
      {24, 4, "Moving Threshold", RW, E, 10, 0, 1023, false},
      {31, 1, "Temperature Limit", RW, E, 80, 0, 100, false},
      {32, 2, "Max Voltage Limit", RW, E, 160, 95, 160, false},
      {34, 2, "Min Voltage Limit", RW, E, 95, 95, 160, false},
      {36, 2, "PWM Limit", RW, E, 885, 0, 885, false},
      {38, 2, "Current Limit", RW, E, current_limit, 0, current_limit, false},
      {40, 4, "Acceleration Limit", RW, E, 32767, 0, 32767, false},
      {44, 4, "Velocity Limit", RW, E, velocity_limit, 0, 1023, false},
      {48, 4, "Max Position Limit", RW, E, 4095, 0, 4095, false},
      {52, 4, "Min Position Limit", RW, E, 0, 0, 4095, false},
      {63, 1, "Shutdown", RW, E, 52, 0, 255, false},
      // RAM: back to these values at every power-up or reboot.
      {64, 1, "Torque Enable", RW, M, 0, 0, 1, false},
      {65, 1, "LED", RW, M, 0, 0, 1, false},
      {68, 1, "Status Return Level", RW, M, 2, 0, 2, false},
      {69, 1, "Registered Instruction", R, M, 0, 0, 1, false},
      {70, 1, "Hardware Error Status", R, M, 0, 0, 255, false},
      {76, 2, "Velocity I Gain", RW, M, 1920, 0, 16383, false},
      {78, 2, "Velocity P Gain", RW, M, 100, 0, 16383, false},
      {80, 2, "Position D Gain", RW, M, 0, 0, 16383, false},
      {82, 2, "Position I Gain", RW, M, 0, 0, 16383, false},
      {84, 2, "Position P Gain", RW, M, 850, 0, 16383, false},
      {88, 2, "Feedforward 2nd Gain", RW, M, 0, 0, 16383, false},
      {90, 2, "Feedforward 1st Gain", RW, M, 0, 0, 16383, false},
      {98, 1, "BUS Watchdog", RW, M, 0, 0, 127, false},
      {100, 2, "Goal PWM", RW, M, 0, -885, 885, true},
      {102, 2, "Goal Current", RW, M, 0, -current_limit, current_limit, true},
      {104, 4, "Goal Velocity", RW, M, 0, -1023, 1023, true},
      {108, 4, "Profile Acceleration", RW, M, 0, 0, 32767, false},
      {112, 4, "Profile Velocity", RW, M, 0, 0, 32767, false},
      {116, 4, "Goal Position", RW, M, 2048, -1048575, 1048575, true},
      {120, 2, "Realtime Tick", R, M, 0, 0, 32767, false},
      {122, 1, "Moving", R, M, 0, 0, 1, false},
      {123, 1, "Moving Status", R, M, 0, 0, 255, false},
      {124, 2, "Present PWM", R, M, 0, -885, 885, true},
      {126, 2, "Present Current", R, M, 0, -current_limit, current_limit, true},
      {128, 4, "Present Velocity", R, M, 0, -1023, 1023, true},
      {132, 4, "Present Position", R, M, 2048, -2147483647, 2147483647, true},
      {136, 4, "Velocity Trajectory", R, M, 0, -1023, 1023, true},
      {140, 4, "Position Trajectory", R, M, 2048, -2147483647, 2147483647, true},
      {144, 2, "Present Input Voltage", R, M, 120, 0, 255, false},
      {146, 1, "Present Temperature", R, M, 25, 0, 255, false},
  };
  for (int n = 1; n <= 56; ++n) {
    t.items.push_back({indirectAddressOf(n), 2, "Indirect Address " + std::to_string(n), RW, M,
                       indirectDataOf(n), 64, 661, false});
  }
  for (int n = 1; n <= 56; ++n) {
    t.items.push_back(
        {indirectDataOf(n), 1, "Indirect Data " + std::to_string(n), RW, M, 0, 0, 255, false});
  }
  std::sort(t.items.begin(), t.items.end(),
            [](const Item& a, const Item& b) { return a.address < b.address; });
  t.size = std::uint16_t(t.items.back().address + t.items.back().size);
  return t;
}

}  // namespace

std::uint16_t indirectAddressOf(int n) {
  return std::uint16_t(n <= 28 ? 168 + 2 * (n - 1) : 578 + 2 * (n - 29));
}

std::uint16_t indirectDataOf(int n) {
  return std::uint16_t(n <= 28 ? 224 + (n - 1) : 634 + (n - 29));
}

int indirectDataIndex(std::uint16_t address) {
  if (address >= 224 && address <= 251)
    return address - 224 + 1;
  if (address >= 634 && address <= 661)
    return address - 634 + 29;
  return 0;
}

const ModelTable& mx106Table() {
  static const ModelTable table = buildTable(kModelMx106, "MX-106(2.0)", 2047, 360, 7);
  return table;
}

const ModelTable& mx64Table() {
  static const ModelTable table = buildTable(kModelMx64, "MX-64(2.0)", 1941, 435, 5);
  return table;
}

const ModelTable* tableForModel(std::uint16_t model_number) {
  if (model_number == kModelMx106)
    return &mx106Table();
  if (model_number == kModelMx64)
    return &mx64Table();
  return nullptr;
}

const Item* itemHolding(const ModelTable& table, std::uint16_t address) {
  for (const Item& item : table.items) {
    if (address >= item.address && address < item.address + item.size)
      return &item;
    if (item.address > address)
      break;
  }
  return nullptr;
}

}  // namespace dyret::hw::mx
