// Packed structs of rs_pkg into and out of the verilated core's ports and
// public signals: the layout rs_formats_gen gives both sides, a VlWide for a
// value of more than 64 bits, else an integer.
#pragma once

#include <cstddef>
#include <cstdint>

#include <verilated.h>

#include "rs_formats.hpp"

namespace rs::port {

template <typename T, std::size_t N>
void put(VlWide<N>& port, const T& v) {
  static_assert(T::WORDS == N, "port width differs from the generated layout");
  uint32_t w[N] = {};
  v.pack(w);
  for (std::size_t i = 0; i < N; ++i) port[i] = w[i];
}
template <typename T>
void put(QData& port, const T& v) {
  static_assert(T::WORDS <= 2, "port width differs from the generated layout");
  uint32_t w[2] = {};
  v.pack(w);
  port = QData(w[0]) | QData(w[1]) << 32;
}
template <typename T>
void put(IData& port, const T& v) {
  static_assert(T::WORDS == 1, "port width differs from the generated layout");
  uint32_t w[1] = {};
  v.pack(w);
  port = w[0];
}
template <typename T, std::size_t N>
T get(const VlWide<N>& port) {
  static_assert(T::WORDS == N, "port width differs from the generated layout");
  uint32_t w[N];
  for (std::size_t i = 0; i < N; ++i) w[i] = port[i];
  return T::unpack(w);
}

// The kind of a packed beat: its MSB (kind is a union's first field, above the body).
template <typename B>
fmt::beat_kind_e packed_kind(const uint32_t* w) {
  static_assert(fmt::beat_kind_e::BeatPrim == fmt::beat_kind_e(0) && int(fmt::beat_kind_e::BeatState) == 1,
                "a one-bit kind");
  return fmt::beat_kind_e((w[(B::WIDTH - 1) / 32] >> ((B::WIDTH - 1) % 32)) & 1u);
}

}  // namespace rs::port
