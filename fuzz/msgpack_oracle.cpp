#include "msgpack_oracle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <msgpack.hpp>
#include <string_view>
#include <variant>
#include <vector>

namespace naokick::fuzz {
namespace {

using lola::FixedString;
using Sink = std::variant<std::span<float>, std::span<std::uint8_t>, std::span<FixedString>,
                          std::span<bool>>;

struct Key {
  std::string_view name;
  Sink sink;
};

bool storeOne(const msgpack::object& o, float& v) {
  if (o.type != msgpack::type::FLOAT32) return false;
  const auto f = static_cast<float>(o.via.f64);  // msgpack-c keeps a float32 as a double
  if (!std::isfinite(f)) return false;
  v = f;
  return true;
}
bool storeOne(const msgpack::object& o, std::uint8_t& v) {
  if (o.type != msgpack::type::POSITIVE_INTEGER || o.via.u64 > 3) return false;
  v = static_cast<std::uint8_t>(o.via.u64);
  return true;
}
bool storeOne(const msgpack::object& o, FixedString& v) {
  if (o.type != msgpack::type::STR || o.via.str.size > FixedString::kCapacity) return false;
  v = FixedString{};
  std::copy_n(o.via.str.ptr, o.via.str.size, v.chars.begin());
  v.length = static_cast<std::uint8_t>(o.via.str.size);
  return true;
}
bool storeOne(const msgpack::object& o, bool& v) {
  if (o.type != msgpack::type::BOOLEAN) return false;
  v = o.via.boolean;
  return true;
}

/// The value of a known key: an array of exactly the sink's length, every element storable.
bool store(const msgpack::object& value, const Sink& sink) {
  return std::visit(
      [&](auto target) {
        if (value.type != msgpack::type::ARRAY || value.via.array.size != target.size()) {
          return false;
        }
        for (std::size_t i = 0; i < target.size(); ++i) {
          if (!storeOne(value.via.array.ptr[i], target[i])) return false;
        }
        return true;
      },
      sink);
}

struct Contract {
  bool unknownKeysRejected;
  bool allKeysRequired;
};

OracleResult walk(const msgpack::object& top, std::span<const Key> keys, Contract contract) {
  OracleResult r;
  r.outcome = OracleOutcome::Rejected;
  if (top.type != msgpack::type::MAP) return r;
  std::uint16_t seen = 0;
  std::uint32_t skipped = 0;
  for (std::uint32_t e = 0; e < top.via.map.size; ++e) {
    const msgpack::object_kv& kv = top.via.map.ptr[e];
    if (kv.key.type != msgpack::type::STR) return r;
    const std::string_view name(kv.key.via.str.ptr, kv.key.via.str.size);
    const auto it =
        std::find_if(keys.begin(), keys.end(), [&](const Key& k) { return k.name == name; });
    if (it == keys.end()) {
      if (contract.unknownKeysRejected) return r;
      ++skipped;
      continue;
    }
    const auto bit = static_cast<std::uint16_t>(1U << (it - keys.begin()));
    if ((seen & bit) != 0 || !store(kv.val, it->sink)) return r;
    seen |= bit;
  }
  if (contract.allKeysRequired && seen != (1U << keys.size()) - 1) return r;
  r.outcome = OracleOutcome::Accepted;
  r.keyMask = seen;
  r.skippedKeys = skipped;
  return r;
}

/// Unpacks the first value and walks it. The limits keep the object API from allocating room
/// for elements that cannot be there (a map32 header claims 4 G pairs in 5 bytes).
OracleResult unpackAndWalk(std::span<const char> bytes, std::span<const Key> keys,
                           Contract contract) {
  OracleResult r;
  if (bytes.empty()) {
    r.outcome = OracleOutcome::Incomplete;
    return r;
  }
  const std::size_t len = std::min(bytes.size(), lola::kMaxFrameBytes);
  const msgpack::unpack_limit limit(len, len, len, len, len);
  std::size_t offset = 0;
  try {
    const msgpack::object_handle h =
        msgpack::unpack(bytes.data(), len, offset, nullptr, nullptr, limit);
    r = walk(h.get(), keys, contract);
    r.consumed = offset;
  } catch (const msgpack::insufficient_bytes&) {
    r.outcome =
        bytes.size() >= lola::kMaxFrameBytes ? OracleOutcome::TooLarge : OracleOutcome::Incomplete;
  } catch (const msgpack::parse_error&) {
    r.outcome = OracleOutcome::Malformed;
  } catch (const msgpack::size_overflow&) {
    r.outcome = OracleOutcome::Unframed;
  }
  return r;
}

}  // namespace

OracleResult oracleDecodeSensor(std::span<const char> bytes, lola::SensorFrame& out) {
  std::array<float, 4> battery{};
  const std::array<Key, 13> keys = {{
      {"Position", std::span<float>(out.position.values)},
      {"Stiffness", std::span<float>(out.stiffness.values)},
      {"Temperature", std::span<float>(out.temperature.values)},
      {"Current", std::span<float>(out.current.values)},
      {"Status", std::span<std::uint8_t>(out.status.values)},
      {"Accelerometer", std::span<float>(out.accelerometer)},
      {"Gyroscope", std::span<float>(out.gyroscope)},
      {"Angles", std::span<float>(out.angles)},
      {"Battery", std::span<float>(battery)},
      {"FSR", std::span<float>(out.fsr)},
      {"Touch", std::span<float>(out.touch)},
      {"Sonar", std::span<float>(out.sonar)},
      {"RobotConfig", std::span<FixedString>(out.robotConfig)},
  }};
  const OracleResult r = unpackAndWalk(bytes, keys, {false, true});
  if (r.outcome == OracleOutcome::Accepted) {
    out.battery = {battery[0], battery[1], battery[2], battery[3]};
  }
  return r;
}

OracleResult oracleDecodeActuator(std::span<const char> bytes, lola::ActuatorFrame& out) {
  // In ActuatorKey order, so that keyMask bits are lola::keyBit()'s.
  const std::array<Key, lola::kActuatorKeyCount> keys = {{
      {"Position", std::span<float>(out.position.values)},
      {"Stiffness", std::span<float>(out.stiffness.values)},
      {"Chest", std::span<float>(out.chest)},
      {"LFoot", std::span<float>(out.lFoot)},
      {"RFoot", std::span<float>(out.rFoot)},
      {"LEar", std::span<float>(out.lEar)},
      {"REar", std::span<float>(out.rEar)},
      {"LEye", std::span<float>(out.lEye)},
      {"REye", std::span<float>(out.rEye)},
      {"Skull", std::span<float>(out.skull)},
      {"Sonar", std::span<bool>(out.sonar)},
  }};
  return unpackAndWalk(bytes, keys, {true, false});
}

}  // namespace naokick::fuzz
