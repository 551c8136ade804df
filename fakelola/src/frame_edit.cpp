#include "naokick/fakelola/frame_edit.hpp"

#include <bit>
#include <cstring>
#include <optional>

namespace naokick::fakelola {

namespace {

std::uint8_t byteAt(std::span<const char> b, std::size_t at) {
  return static_cast<std::uint8_t>(b[at]);
}

/// Big-endian unsigned of `n` bytes at `at`; nothing past the end.
std::optional<std::uint32_t> bigEndian(std::span<const char> b, std::size_t at, std::size_t n) {
  if (at + n > b.size()) return std::nullopt;
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v = (v << 8) | byteAt(b, at + i);
  return v;
}

/// A container's or string's header: how long the header is and how many elements (entries
/// for a map, bytes for a string) follow.
struct Header {
  std::size_t bytes = 0;
  std::uint32_t length = 0;
  enum Kind : std::uint8_t { Scalar, String, Array, Map } kind = Scalar;
  std::size_t scalarBytes = 0;  // for a scalar: the whole value
};

std::optional<Header> header(std::span<const char> b, std::size_t at) {
  if (at >= b.size()) return std::nullopt;
  const std::uint8_t t = byteAt(b, at);
  const auto sized = [&](Header::Kind k, std::size_t lenBytes) -> std::optional<Header> {
    const auto n = bigEndian(b, at + 1, lenBytes);
    if (!n) return std::nullopt;
    return Header{1 + lenBytes, *n, k, 0};
  };
  if (t <= 0x7f || t >= 0xe0) return Header{0, 0, Header::Scalar, 1};  // fixints
  if (t <= 0x8f) return Header{1, t & 0x0fU, Header::Map, 0};
  if (t <= 0x9f) return Header{1, t & 0x0fU, Header::Array, 0};
  if (t <= 0xbf) return Header{1, t & 0x1fU, Header::String, 0};
  switch (t) {
    case 0xc0:  // nil
    case 0xc2:  // false
    case 0xc3:  // true
      return Header{0, 0, Header::Scalar, 1};
    case 0xcc:  // uint8
    case 0xd0:  // int8
      return Header{0, 0, Header::Scalar, 2};
    case 0xcd:
    case 0xd1:
      return Header{0, 0, Header::Scalar, 3};
    case 0xca:  // float32
    case 0xce:
    case 0xd2:
      return Header{0, 0, Header::Scalar, 5};
    case 0xcb:  // float64
      return Header{0, 0, Header::Scalar, 9};
    case 0xd9:
      return sized(Header::String, 1);
    case 0xda:
      return sized(Header::String, 2);
    case 0xdc:
      return sized(Header::Array, 2);
    case 0xde:
      return sized(Header::Map, 2);
    default:
      return std::nullopt;
  }
}

/// Where the value at `at` ends. `depth` bounds the nesting (a sensor frame nests two deep).
std::optional<std::size_t> skipValue(std::span<const char> b, std::size_t at, int depth = 0) {
  const auto h = header(b, at);
  if (!h || depth > 8) return std::nullopt;
  std::size_t end = at + h->bytes;
  switch (h->kind) {
    case Header::Scalar:
      end = at + h->scalarBytes;
      break;
    case Header::String:
      end += h->length;
      break;
    case Header::Array:
    case Header::Map: {
      const std::uint64_t items =
          h->kind == Header::Map ? 2ULL * h->length : static_cast<std::uint64_t>(h->length);
      for (std::uint64_t i = 0; i < items; ++i) {
        const auto next = skipValue(b, end, depth + 1);
        if (!next) return std::nullopt;
        end = *next;
      }
      break;
    }
  }
  if (end > b.size()) return std::nullopt;
  return end;
}

/// A top-level map entry: where its key starts, where its value starts and ends.
struct Entry {
  std::size_t keyAt = 0;
  std::size_t valueAt = 0;
  std::size_t end = 0;
};

/// The entry of top-level key `key`, and the map's header.
std::optional<Entry> findKey(std::span<const char> b, std::string_view key, Header& map) {
  const auto h = header(b, 0);
  if (!h || h->kind != Header::Map) return std::nullopt;
  map = *h;
  std::size_t at = h->bytes;
  for (std::uint32_t i = 0; i < h->length; ++i) {
    const auto k = header(b, at);
    const auto valueAt = skipValue(b, at);
    if (!k || !valueAt) return std::nullopt;
    const auto end = skipValue(b, *valueAt);
    if (!end) return std::nullopt;
    const std::string_view name(b.data() + at + k->bytes, *valueAt - at - k->bytes);
    if (k->kind == Header::String && name == key) return Entry{at, *valueAt, *end};
    at = *end;
  }
  return std::nullopt;
}

void putFloat32(char* at, float v) {
  const auto bits = std::bit_cast<std::uint32_t>(v);
  at[0] = static_cast<char>(0xca);
  for (int i = 0; i < 4; ++i) at[1 + i] = static_cast<char>(bits >> (24 - 8 * i));
}

}  // namespace

bool setFloatElement(std::span<char> frame, std::string_view key, std::uint32_t index,
                     float value) {
  Header map;
  const auto entry = findKey(frame, key, map);
  if (!entry) return false;
  const auto array = header(frame, entry->valueAt);
  if (!array || array->kind != Header::Array || index >= array->length) return false;
  std::size_t at = entry->valueAt + array->bytes;
  for (std::uint32_t i = 0; i < index; ++i) at = skipValue(frame, at).value_or(frame.size());
  if (at + 5 > frame.size() || byteAt(frame, at) != 0xca) return false;
  putFloat32(frame.data() + at, value);
  return true;
}

std::size_t copyWithoutKey(std::span<const char> frame, std::string_view key, std::span<char> out) {
  Header map;
  const auto entry = findKey(frame, key, map);
  if (!entry || map.bytes != 1 || frame.size() > out.size()) return 0;  // a fixmap: 13 keys
  const std::size_t removed = entry->end - entry->keyAt;
  out[0] = static_cast<char>(0x80 | (map.length - 1));
  std::memcpy(out.data() + 1, frame.data() + 1, entry->keyAt - 1);
  std::memcpy(out.data() + entry->keyAt, frame.data() + entry->end, frame.size() - entry->end);
  return frame.size() - removed;
}

std::size_t copyWidened(std::span<const char> frame, std::span<char> out) {
  std::size_t from = 0;
  std::size_t to = 0;
  // Walks value by value: a 0xca byte inside a string or inside a float's bits is not a float.
  while (from < frame.size()) {
    const auto h = header(frame, from);
    if (!h) return 0;
    std::size_t n = h->kind == Header::Scalar ? h->scalarBytes : h->bytes;
    if (h->kind == Header::String) n += h->length;  // the string's body, copied whole
    if (from + n > frame.size()) return 0;
    if (byteAt(frame, from) == 0xca) {
      if (to + 9 > out.size()) return 0;
      const auto bits = bigEndian(frame, from + 1, 4).value_or(0);
      const auto wide =
          std::bit_cast<std::uint64_t>(static_cast<double>(std::bit_cast<float>(bits)));
      out[to] = static_cast<char>(0xcb);
      for (int i = 0; i < 8; ++i) out[to + 1 + i] = static_cast<char>(wide >> (56 - 8 * i));
      to += 9;
    } else {
      if (to + n > out.size()) return 0;
      std::memcpy(out.data() + to, frame.data() + from, n);
      to += n;
    }
    from += n;
  }
  return to;
}

}  // namespace naokick::fakelola
