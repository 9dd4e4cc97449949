#include "veer_runtime/action_types.hpp"

#include <cctype>
#include <mutex>
#include <random>

#include "veer_runtime/error.hpp"

namespace veer {

GoalId random_goal_id() {
  static std::mutex mutex;
  static std::mt19937_64 engine{std::random_device{}()};
  GoalId id{};
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (std::size_t i = 0; i < id.size(); i += 8) {
      uint64_t bits = engine();
      for (std::size_t j = 0; j < 8; ++j) id[i + j] = static_cast<uint8_t>(bits >> (8 * j));
    }
  }
  id[6] = static_cast<uint8_t>((id[6] & 0x0f) | 0x40);  // version 4
  id[8] = static_cast<uint8_t>((id[8] & 0x3f) | 0x80);  // RFC 4122 variant
  return id;
}

std::string to_string(const GoalId& id) {
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < id.size(); ++i) {
    if (i == 4 || i == 6 || i == 8 || i == 10) s += '-';
    s += hex[id[i] >> 4];
    s += hex[id[i] & 0xf];
  }
  return s;
}

GoalId goal_id_from_string(const std::string& text) {
  std::string digits;
  for (char c : text) {
    if (c == '-') continue;
    if (!std::isxdigit(static_cast<unsigned char>(c))) {
      throw Error("'" + text + "' is not a goal id: '" + std::string(1, c) +
                  "' is not a hex digit");
    }
    digits += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (digits.size() != 32) {
    throw Error("'" + text + "' is not a goal id: it has " + std::to_string(digits.size()) +
                " hex digits, a UUID has 32");
  }
  GoalId id{};
  for (std::size_t i = 0; i < id.size(); ++i) {
    id[i] = static_cast<uint8_t>(std::stoi(digits.substr(2 * i, 2), nullptr, 16));
  }
  return id;
}

bool is_zero(const GoalId& id) {
  for (uint8_t b : id) {
    if (b != 0) return false;
  }
  return true;
}

const char* to_string(GoalStatus status) {
  switch (status) {
    case GoalStatus::Unknown:
      return "UNKNOWN";
    case GoalStatus::Accepted:
      return "ACCEPTED";
    case GoalStatus::Executing:
      return "EXECUTING";
    case GoalStatus::Canceling:
      return "CANCELING";
    case GoalStatus::Succeeded:
      return "SUCCEEDED";
    case GoalStatus::Canceled:
      return "CANCELED";
    case GoalStatus::Aborted:
      return "ABORTED";
  }
  return "UNKNOWN";
}

bool is_terminal(GoalStatus status) {
  return status == GoalStatus::Succeeded || status == GoalStatus::Canceled ||
         status == GoalStatus::Aborted;
}

const char* to_string(CancelReturnCode code) {
  switch (code) {
    case CancelReturnCode::None:
      return "ERROR_NONE";
    case CancelReturnCode::Rejected:
      return "ERROR_REJECTED";
    case CancelReturnCode::UnknownGoalId:
      return "ERROR_UNKNOWN_GOAL_ID";
    case CancelReturnCode::GoalTerminated:
      return "ERROR_GOAL_TERMINATED";
  }
  return "ERROR_REJECTED";
}

}  // namespace veer
