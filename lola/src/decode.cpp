#include "naokick/lola/decode.hpp"

#include <fmt/format.h>

#include <cmath>
#include <msgpack.hpp>

namespace naokick::lola {
namespace {

enum class ValueKind : std::uint8_t { Float32, Status, String, Bool };

/// One key of a frame type and where its values go.
struct Field {
  std::string_view key;
  ValueKind kind;
  std::uint16_t length;
  void* target;
};

constexpr std::size_t kMaxFields = 16;

/// The msgpack visitor: walks one frame, checks it against the field table, stores values.
/// It never stops the parser early, so even a faulty frame is walked to its end and the
/// caller learns how long it was. Only the first fault is kept.
class StrictVisitor {
 public:
  void bind(std::span<const Field> fields, bool unknownKeysAreFaults, bool allKeysRequired) {
    fields_ = fields;
    unknownKeysAreFaults_ = unknownKeysAreFaults;
    allKeysRequired_ = allKeysRequired;
  }

  // Called by msgpack's parser through context::init().
  void init() {
    result_ = DecodeResult{};
    depth_ = 0;
    inKey_ = false;
    field_ = -1;
    skipping_ = false;
    element_ = 0;
    sawTopMap_ = false;
  }

  DecodeResult& result() { return result_; }

  void finish() {
    if (!result_.ok()) return;
    if (!sawTopMap_) return fail(DecodeFault::NotAMap, "");
    if (!allKeysRequired_) return;
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      if ((result_.keyMask & (1U << i)) == 0) return fail(DecodeFault::MissingKey, fields_[i].key);
    }
  }

  bool visit_nil() { return notStorable(); }
  bool visit_boolean(bool v) {
    if (!elementOf(ValueKind::Bool)) return true;
    static_cast<bool*>(target())[element_] = v;
    return true;
  }
  bool visit_positive_integer(std::uint64_t v) {
    if (!elementOf(ValueKind::Status)) return true;
    if (v > 3) return failHere(DecodeFault::OutOfRange);
    static_cast<std::uint8_t*>(target())[element_] = static_cast<std::uint8_t>(v);
    return true;
  }
  // msgpack-c hands every signed encoding (int8 … int64) here, whatever its sign: a Status
  // of 0–3 sent as a signed int is fine, a real negative is out of range.
  bool visit_negative_integer(std::int64_t v) {
    if (!elementOf(ValueKind::Status)) return true;
    if (v < 0 || v > 3) return failHere(DecodeFault::OutOfRange);
    static_cast<std::uint8_t*>(target())[element_] = static_cast<std::uint8_t>(v);
    return true;
  }
  bool visit_float32(float v) {
    if (!elementOf(ValueKind::Float32)) return true;
    if (!std::isfinite(v)) return failHere(DecodeFault::NonFinite);
    static_cast<float*>(target())[element_] = v;
    return true;
  }
  bool visit_float64(double) { return notStorable(); }
  bool visit_str(const char* s, std::uint32_t n) {
    const std::string_view text(s, n);
    if (depth_ == 1 && inKey_) return key(text);
    if (!elementOf(ValueKind::String)) return true;
    if (!static_cast<FixedString*>(target())[element_].assign(text)) {
      return failHere(DecodeFault::StringTooLong);
    }
    return true;
  }
  bool visit_bin(const char*, std::uint32_t) { return notStorable(); }
  bool visit_ext(const char*, std::uint32_t) { return notStorable(); }

  bool start_array(std::uint32_t n) {
    if (depth_ == 0) {
      fail(DecodeFault::NotAMap, "");
    } else if (depth_ == 1 && inKey_) {
      fail(DecodeFault::NonStringKey, "");
    } else if (skipping_) {
      // the value of an unknown or duplicate key: walk over it
    } else if (depth_ == 1 && field_ >= 0 && n != fields_[field_].length) {
      if (result_.ok()) result_.element = n;
      fail(DecodeFault::WrongLength, fields_[field_].key);
    } else if (depth_ >= 2) {
      failHere(DecodeFault::WrongType);  // an array inside an array
    }
    ++depth_;
    element_ = 0;
    return true;
  }
  bool start_array_item() { return true; }
  bool end_array_item() {
    if (depth_ == 2) ++element_;
    return true;
  }
  bool end_array() {
    --depth_;
    return true;
  }
  bool start_map(std::uint32_t) {
    if (depth_ == 0) {
      sawTopMap_ = true;
    } else if (depth_ == 1 && inKey_) {
      fail(DecodeFault::NonStringKey, "");
    } else if (!skipping_) {
      failHere(DecodeFault::WrongType);  // a map where an array or a scalar belongs
    }
    ++depth_;
    return true;
  }
  bool start_map_key() {
    if (depth_ == 1) {
      inKey_ = true;
      field_ = -1;
      skipping_ = false;
    }
    return true;
  }
  bool end_map_key() {
    if (depth_ == 1) inKey_ = false;
    return true;
  }
  bool start_map_value() { return true; }
  bool end_map_value() { return true; }
  bool end_map() {
    --depth_;
    return true;
  }
  void parse_error(std::size_t, std::size_t) {}
  void insufficient_bytes(std::size_t, std::size_t) {}
  bool referenced() const { return false; }
  void set_referenced(bool) {}

 private:
  void fail(DecodeFault f, std::string_view key) {
    if (!result_.ok()) return;
    result_.fault = f;
    result_.key.assign(key);
  }
  bool failHere(DecodeFault f) {
    if (!result_.ok()) return true;
    result_.element = element_;
    fail(f, field_ >= 0 ? fields_[field_].key : std::string_view{});
    return true;
  }

  bool key(std::string_view text) {
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      if (fields_[i].key != text) continue;
      const auto bit = static_cast<std::uint16_t>(1U << i);
      if (result_.keyMask & bit) {
        fail(DecodeFault::DuplicateKey, text);
        skipping_ = true;
        return true;
      }
      result_.keyMask |= bit;
      field_ = static_cast<int>(i);
      return true;
    }
    skipping_ = true;
    if (unknownKeysAreFaults_) {
      fail(DecodeFault::UnknownKey, text);
    } else {
      ++result_.skippedKeys;
    }
    return true;
  }

  /// A scalar arrived: true when it is an element of the current field's array and of `kind`,
  /// i.e. it should be stored; otherwise the fault (if any) is recorded and false returned.
  bool elementOf(ValueKind kind) { return scalar(kind, true); }
  /// A value no field takes (nil, float64, bin, ext): a fault where it lands in a field.
  /// Returns true so the parser walks on to the frame's end.
  bool notStorable() {
    scalar(ValueKind::Float32, false);
    return true;
  }

  bool scalar(ValueKind kind, bool storable) {
    if (depth_ == 0) {
      fail(DecodeFault::NotAMap, "");
      return false;
    }
    if (depth_ == 1 && inKey_) {
      fail(DecodeFault::NonStringKey, "");
      return false;
    }
    if (skipping_ || field_ < 0) return false;
    if (depth_ == 1) {  // a bare scalar where an array belongs
      failHere(DecodeFault::WrongType);
      return false;
    }
    if (depth_ > 2) return false;  // inside a nested container: already a fault
    if (!storable || fields_[field_].kind != kind) {
      failHere(DecodeFault::WrongType);
      return false;
    }
    return result_.ok();  // after a fault nothing more is stored
  }

  void* target() const { return fields_[field_].target; }

  std::span<const Field> fields_;
  bool unknownKeysAreFaults_ = true;
  bool allKeysRequired_ = true;
  DecodeResult result_;
  int depth_ = 0;
  bool inKey_ = false;
  int field_ = -1;
  bool skipping_ = false;
  std::uint32_t element_ = 0;
  bool sawTopMap_ = false;
};

struct ParseHelper : msgpack::detail::context<ParseHelper> {
  explicit ParseHelper(StrictVisitor& v) : visitor_(v) {}
  StrictVisitor& visitor() const { return visitor_; }
  StrictVisitor& visitor_;
};

}  // namespace

struct FrameDecoder::Impl {
  StrictVisitor visitor;
  ParseHelper parser{visitor};  // owns the parser's stack, reserved once

  DecodeResult run(std::span<const char> bytes, std::span<const Field> fields, bool unknownFaults,
                   bool allRequired) {
    visitor.bind(fields, unknownFaults, allRequired);
    parser.init();
    std::size_t offset = 0;
    const std::size_t len = std::min(bytes.size(), kMaxFrameBytes);
    if (len == 0) {
      visitor.result().fault = DecodeFault::Incomplete;
      return visitor.result();
    }
    const msgpack::parse_return ret = parser.execute(bytes.data(), len, offset);
    DecodeResult& r = visitor.result();
    switch (ret) {
      case msgpack::PARSE_SUCCESS:
      case msgpack::PARSE_EXTRA_BYTES:
        r.consumed = offset;
        visitor.finish();
        break;
      case msgpack::PARSE_CONTINUE:
        r = DecodeResult{};
        r.fault = bytes.size() >= kMaxFrameBytes ? DecodeFault::TooLarge : DecodeFault::Incomplete;
        break;
      default:
        r = DecodeResult{};
        r.fault = DecodeFault::Malformed;
        break;
    }
    return r;
  }
};

FrameDecoder::FrameDecoder() : impl_(std::make_unique<Impl>()) {}
FrameDecoder::~FrameDecoder() = default;

DecodeResult FrameDecoder::decodeSensor(std::span<const char> bytes, SensorFrame& out) {
  const std::array<Field, 13> fields = {{
      {"Position", ValueKind::Float32, 25, out.position.data()},
      {"Stiffness", ValueKind::Float32, 25, out.stiffness.data()},
      {"Temperature", ValueKind::Float32, 25, out.temperature.data()},
      {"Current", ValueKind::Float32, 25, out.current.data()},
      {"Status", ValueKind::Status, 25, out.status.data()},
      {"Accelerometer", ValueKind::Float32, 3, out.accelerometer.data()},
      {"Gyroscope", ValueKind::Float32, 3, out.gyroscope.data()},
      {"Angles", ValueKind::Float32, 2, out.angles.data()},
      {"Battery", ValueKind::Float32, 4, &out.battery.charge},  // four floats in a row
      {"FSR", ValueKind::Float32, 8, out.fsr.data()},
      {"Touch", ValueKind::Float32, 14, out.touch.data()},
      {"Sonar", ValueKind::Float32, 2, out.sonar.data()},
      {"RobotConfig", ValueKind::String, 4, out.robotConfig.data()},
  }};
  static_assert(sizeof(Battery) == 4 * sizeof(float));
  return impl_->run(bytes, fields, /*unknownFaults=*/false, /*allRequired=*/true);
}

DecodeResult FrameDecoder::decodeActuator(std::span<const char> bytes, ActuatorFrame& out) {
  // Same order as ActuatorKey, so keyMask bits line up with keyBit().
  const std::array<Field, kActuatorKeyCount> fields = {{
      {"Position", ValueKind::Float32, 25, out.position.data()},
      {"Stiffness", ValueKind::Float32, 25, out.stiffness.data()},
      {"Chest", ValueKind::Float32, 3, out.chest.data()},
      {"LFoot", ValueKind::Float32, 3, out.lFoot.data()},
      {"RFoot", ValueKind::Float32, 3, out.rFoot.data()},
      {"LEar", ValueKind::Float32, 10, out.lEar.data()},
      {"REar", ValueKind::Float32, 10, out.rEar.data()},
      {"LEye", ValueKind::Float32, 24, out.lEye.data()},
      {"REye", ValueKind::Float32, 24, out.rEye.data()},
      {"Skull", ValueKind::Float32, 12, out.skull.data()},
      {"Sonar", ValueKind::Bool, 2, out.sonar.data()},
  }};
  return impl_->run(bytes, fields, /*unknownFaults=*/true, /*allRequired=*/false);
}

std::string_view faultName(DecodeFault f) {
  switch (f) {
    case DecodeFault::None:
      return "none";
    case DecodeFault::Incomplete:
      return "incomplete";
    case DecodeFault::Malformed:
      return "malformed";
    case DecodeFault::TooLarge:
      return "too_large";
    case DecodeFault::NotAMap:
      return "not_a_map";
    case DecodeFault::NonStringKey:
      return "non_string_key";
    case DecodeFault::UnknownKey:
      return "unknown_key";
    case DecodeFault::DuplicateKey:
      return "duplicate_key";
    case DecodeFault::MissingKey:
      return "missing_key";
    case DecodeFault::WrongType:
      return "wrong_type";
    case DecodeFault::WrongLength:
      return "wrong_length";
    case DecodeFault::NonFinite:
      return "non_finite";
    case DecodeFault::OutOfRange:
      return "out_of_range";
    case DecodeFault::StringTooLong:
      return "string_too_long";
  }
  return "unknown_fault";
}

std::string DecodeResult::describe() const {
  if (ok()) return "ok";
  std::string s(faultName(fault));
  if (key.length > 0) s += fmt::format(" at key '{}'", key.view());
  if (fault == DecodeFault::WrongLength) {
    s += fmt::format(" (has {} elements)", element);
  } else if (fault == DecodeFault::WrongType || fault == DecodeFault::NonFinite ||
             fault == DecodeFault::OutOfRange || fault == DecodeFault::StringTooLong) {
    s += fmt::format(" element {}", element);
  }
  return s;
}

}  // namespace naokick::lola
