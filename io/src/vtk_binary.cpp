#include "vtk_binary.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#ifdef CVTMESH_WITH_ZLIB
#include <zlib.h>
#endif

namespace cvtmesh::vtk {

namespace {

[[noreturn]] void fail(const std::string& what) { throw DecodeError(what); }

void to_host_order(char* p, std::size_t width, bool big_endian) {
  if (big_endian) std::reverse(p, p + width);  // cvtmesh runs on little-endian machines
}

// The n header words at p.
std::vector<std::uint64_t> header_words(const char* p, std::size_t n, const Encoding& e) {
  const std::size_t w = e.header64 ? 8 : 4;
  std::vector<std::uint64_t> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    char b[8] = {};
    std::memcpy(b, p + k * w, w);
    to_host_order(b, w, e.big_endian);
    if (e.header64) std::memcpy(&out[k], b, 8);
    else {
      std::uint32_t v;
      std::memcpy(&v, b, 4);
      out[k] = v;
    }
  }
  return out;
}

// The compression header [#blocks, block size, partial last block size]
// checked against what the file can hold; returns the uncompressed size.
std::uint64_t uncompressed_size(const std::vector<std::uint64_t>& h, std::size_t available) {
  const std::uint64_t blocks = h[0], block = h[1], last = h[2];
  if (blocks > available) fail("a compression header announcing more blocks than the file holds");
  if (last > block) fail("a compression header whose last block is larger than a block");
  if (blocks > 0 && block > std::numeric_limits<std::uint64_t>::max() / blocks)
    fail("a compression header with an impossible size");
  const std::uint64_t total = blocks == 0 ? 0 : last == 0 ? blocks * block : (blocks - 1) * block + last;
  // zlib cannot expand more than about 1032:1.
  if (total / 1100 > available + 64) fail("a compression header larger than the data can hold");
  return total;
}

std::string inflate_blocks(const std::vector<std::uint64_t>& h, const std::vector<std::uint64_t>& sizes,
                           const char* data, std::size_t available) {
  std::uint64_t need = 0;
  for (std::uint64_t s : sizes) {
    if (s > available) fail("a compressed block larger than the data");
    need += s;
  }
  if (need > available) fail("compressed blocks larger than the data");
  const std::uint64_t total = uncompressed_size(h, available);
#ifdef CVTMESH_WITH_ZLIB
  std::string out(total, '\0');
  std::size_t at = 0, from = 0;
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    const std::uint64_t want = (b + 1 == sizes.size() && h[2] != 0) ? h[2] : h[1];
    uLongf got = static_cast<uLongf>(want);
    if (uncompress(reinterpret_cast<Bytef*>(&out[at]), &got, reinterpret_cast<const Bytef*>(data + from),
                   static_cast<uLong>(sizes[b])) != Z_OK ||
        got != want)
      fail("a zlib block that does not inflate to its announced size");
    at += want;
    from += sizes[b];
  }
  return out;
#else
  (void)data;
  (void)total;
  fail("zlib-compressed data (this cvtmesh was built without zlib; save the file uncompressed)");
#endif
}

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

// A base64 reader over text that may hold several independently padded
// chunks (VTK encodes a header and its data separately) and whitespace.
class Base64 {
 public:
  Base64(const char* text, std::size_t size) : p_(text), end_(text + size) {}
  /// The next n bytes of the current chunk.
  std::string take(std::size_t n) {
    std::string out;
    out.reserve(std::min<std::size_t>(n, static_cast<std::size_t>(end_ - p_)));  // a header may lie
    while (out.size() < n) {
      if (have_ == 0 && !refill()) fail("base64 data shorter than its header announces");
      const std::size_t k = std::min<std::size_t>(have_, n - out.size());
      out.append(buf_ + used_, k);
      used_ += k;
      have_ -= k;
    }
    return out;
  }
  /// Drops the rest of the current chunk's last quantum (VTK pads the header
  /// chunk with '='), so that the next take starts a new chunk.
  void end_chunk() { have_ = 0; }
  /// Whether the last quantum read was padded (the chunk ended there).
  bool padded() const { return padded_; }

 private:
  bool refill() {
    int v[4], n = 0, pad = 0;
    while (n < 4 && p_ < end_) {
      const char c = *p_++;
      if (c == '=') {
        v[n++] = 0, ++pad;
      } else if (c == ' ' || c == '\n' || c == '\r' || c == '\t') {
        continue;
      } else {
        v[n] = base64_value(c);
        if (v[n] < 0 || pad) fail("a character that is not base64");
        ++n;
      }
    }
    if (n == 0) return false;
    if (n < 4) fail("base64 data cut short");
    const std::uint32_t w = (v[0] << 18) | (v[1] << 12) | (v[2] << 6) | v[3];
    buf_[0] = static_cast<char>(w >> 16), buf_[1] = static_cast<char>(w >> 8), buf_[2] = static_cast<char>(w);
    used_ = 0;
    have_ = 3 - std::min(pad, 2);
    padded_ = pad > 0;
    return true;
  }
  const char* p_;
  const char* end_;
  char buf_[3] = {};
  std::size_t used_ = 0, have_ = 0;
  bool padded_ = false;
};

}  // namespace

bool inflate_available() {
#ifdef CVTMESH_WITH_ZLIB
  return true;
#else
  return false;
#endif
}

std::string decode_raw(const char* data, std::size_t size, const Encoding& e) {
  const std::size_t w = e.header64 ? 8 : 4;
  if (!e.compressed) {
    if (size < w) fail("appended data shorter than an array header");
    const std::uint64_t n = header_words(data, 1, e)[0];
    if (n > size - w) fail("an array longer than the appended data");
    return std::string(data + w, n);
  }
  if (size < 3 * w) fail("appended data shorter than a compression header");
  const std::vector<std::uint64_t> h = header_words(data, 3, e);
  if (h[0] > (size - 3 * w) / w) fail("a compression header announcing more blocks than the file holds");
  const std::vector<std::uint64_t> sizes = header_words(data + 3 * w, h[0], e);
  const std::size_t head = (3 + h[0]) * w;
  return inflate_blocks(h, sizes, data + head, size - head);
}

std::string decode_base64(const char* text, std::size_t size, const Encoding& e) {
  const std::size_t w = e.header64 ? 8 : 4;
  Base64 in(text, size);
  if (!e.compressed) {
    // The byte count, encoded on its own (padded) or together with the data.
    const std::string head = in.take(w);
    if (in.padded()) in.end_chunk();
    const std::uint64_t n = header_words(head.data(), 1, e)[0];
    if (n > size) fail("an array longer than its base64 text");
    return in.take(n);
  }
  const std::string first = in.take(3 * w);
  const std::vector<std::uint64_t> h = header_words(first.data(), 3, e);
  if (h[0] > size / w) fail("a compression header announcing more blocks than the text holds");
  const std::string rest = in.take(h[0] * w);
  in.end_chunk();
  const std::vector<std::uint64_t> sizes = header_words(rest.data(), h[0], e);
  std::uint64_t need = 0;
  for (std::uint64_t s : sizes) {
    if (s > size) fail("a compressed block larger than its base64 text");
    need += s;
  }
  if (need > size) fail("compressed blocks larger than their base64 text");
  const std::string blocks = in.take(need);
  return inflate_blocks(h, sizes, blocks.data(), blocks.size());
}

std::vector<double> to_numbers(const std::string& bytes, const std::string& type, const Encoding& e) {
  struct Type {
    const char* name;
    std::size_t width;
    double (*read)(const char*);
  };
  static const Type types[] = {
      {"Int8", 1, [](const char* p) { std::int8_t v; std::memcpy(&v, p, 1); return double(v); }},
      {"UInt8", 1, [](const char* p) { std::uint8_t v; std::memcpy(&v, p, 1); return double(v); }},
      {"Int16", 2, [](const char* p) { std::int16_t v; std::memcpy(&v, p, 2); return double(v); }},
      {"UInt16", 2, [](const char* p) { std::uint16_t v; std::memcpy(&v, p, 2); return double(v); }},
      {"Int32", 4, [](const char* p) { std::int32_t v; std::memcpy(&v, p, 4); return double(v); }},
      {"UInt32", 4, [](const char* p) { std::uint32_t v; std::memcpy(&v, p, 4); return double(v); }},
      {"Int64", 8, [](const char* p) { std::int64_t v; std::memcpy(&v, p, 8); return double(v); }},
      {"UInt64", 8, [](const char* p) { std::uint64_t v; std::memcpy(&v, p, 8); return double(v); }},
      {"Float32", 4, [](const char* p) { float v; std::memcpy(&v, p, 4); return double(v); }},
      {"Float64", 8, [](const char* p) { double v; std::memcpy(&v, p, 8); return v; }},
  };
  const Type* t = std::find_if(std::begin(types), std::end(types), [&](const Type& x) { return type == x.name; });
  if (t == std::end(types)) fail("a data type VTK writes (found \"" + type + "\")");
  if (bytes.size() % t->width) fail("a byte count that is a multiple of the size of " + type);
  std::vector<double> out(bytes.size() / t->width);
  char b[8];
  for (std::size_t k = 0; k < out.size(); ++k) {
    std::memcpy(b, bytes.data() + k * t->width, t->width);
    to_host_order(b, t->width, e.big_endian);
    out[k] = t->read(b);
  }
  return out;
}

}  // namespace cvtmesh::vtk
