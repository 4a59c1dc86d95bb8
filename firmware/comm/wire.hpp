#pragma once
// Little-endian field packing for frame payloads (floating point as IEEE 754 binary64 bit patterns).

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace rocket::comm {

// Sequential writer over a fixed buffer; ok() turns false (and writes stop) on overflow.
class WireWriter {
 public:
  WireWriter(std::uint8_t* buf, std::size_t cap) : buf_(buf), cap_(cap) {}
  void u8(std::uint8_t v) { put(v, 1); }
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    put(bits, 8);
  }
  std::size_t size() const { return n_; }
  bool ok() const { return ok_; }

 private:
  void put(std::uint64_t v, std::size_t bytes) {
    if (n_ + bytes > cap_) {
      ok_ = false;
      return;
    }
    for (std::size_t i = 0; i < bytes; ++i) buf_[n_++] = static_cast<std::uint8_t>((v >> (8U * i)) & 0xFFU);
  }
  std::uint8_t* buf_;
  std::size_t cap_;
  std::size_t n_ = 0;
  bool ok_ = true;
};

// Sequential reader; ok() turns false (and reads return 0) past the end.
class WireReader {
 public:
  WireReader(const std::uint8_t* buf, std::size_t n) : buf_(buf), n_(n) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(get(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(get(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(get(4)); }
  double f64() {
    const std::uint64_t bits = get(8);
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  bool ok() const { return ok_; }
  bool at_end() const { return pos_ == n_; }

 private:
  std::uint64_t get(std::size_t bytes) {
    if (pos_ + bytes > n_) {
      ok_ = false;
      return 0;
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(buf_[pos_++]) << (8U * i);
    return v;
  }
  const std::uint8_t* buf_;
  std::size_t n_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace rocket::comm
