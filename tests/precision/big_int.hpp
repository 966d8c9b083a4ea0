// A signed integer of any size, for exact references whose products outgrow
// __int128 (perspective-correct values: products of three w's and more).
// Just what the precision tests need: +, -, *, comparison.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace rs::prec {

class BigInt {
 public:
  BigInt() = default;
  BigInt(__int128 v) : neg_(v < 0) {  // NOLINT: implicit on purpose, from any integer
    unsigned __int128 m = v < 0 ? (unsigned __int128)(-(v + 1)) + 1 : (unsigned __int128)v;
    while (m) {
      mag_.push_back(uint32_t(m));
      m >>= 32;
    }
  }

  friend BigInt operator*(const BigInt& a, const BigInt& b) {
    BigInt r;
    if (a.zero() || b.zero()) return r;
    r.mag_.assign(a.mag_.size() + b.mag_.size(), 0);
    for (size_t i = 0; i < a.mag_.size(); ++i) {
      uint64_t carry = 0;
      for (size_t j = 0; j < b.mag_.size(); ++j) {
        const uint64_t t = uint64_t(a.mag_[i]) * b.mag_[j] + r.mag_[i + j] + carry;
        r.mag_[i + j] = uint32_t(t);
        carry = t >> 32;
      }
      r.mag_[i + b.mag_.size()] = uint32_t(carry);
    }
    r.neg_ = a.neg_ != b.neg_;
    r.trim();
    return r;
  }
  friend BigInt operator+(const BigInt& a, const BigInt& b) {
    if (a.neg_ == b.neg_) {
      BigInt r = add_mag(a, b);
      r.neg_ = a.neg_;
      r.trim();
      return r;
    }
    // Different signs: the larger magnitude minus the smaller, with its sign.
    const bool a_big = cmp_mag(a, b) >= 0;
    BigInt r = a_big ? sub_mag(a, b) : sub_mag(b, a);
    r.neg_ = a_big ? a.neg_ : b.neg_;
    r.trim();
    return r;
  }
  friend BigInt operator-(const BigInt& a, const BigInt& b) { return a + (-b); }
  BigInt operator-() const {
    BigInt r = *this;
    if (!r.zero()) r.neg_ = !r.neg_;
    return r;
  }
  BigInt abs() const {
    BigInt r = *this;
    r.neg_ = false;
    return r;
  }
  friend bool operator<(const BigInt& a, const BigInt& b) {
    if (a.neg_ != b.neg_) return a.neg_;
    const int c = cmp_mag(a, b);
    return a.neg_ ? c > 0 : c < 0;
  }
  friend bool operator<=(const BigInt& a, const BigInt& b) { return !(b < a); }
  friend bool operator==(const BigInt& a, const BigInt& b) { return a.neg_ == b.neg_ && a.mag_ == b.mag_; }
  bool zero() const { return mag_.empty(); }
  bool negative() const { return neg_; }
  // Approximately, for messages.
  long double to_ld() const {
    long double v = 0;
    for (size_t i = mag_.size(); i-- > 0;) v = v * 4294967296.0L + mag_[i];
    return neg_ ? -v : v;
  }

 private:
  static int cmp_mag(const BigInt& a, const BigInt& b) {
    if (a.mag_.size() != b.mag_.size()) return a.mag_.size() < b.mag_.size() ? -1 : 1;
    for (size_t i = a.mag_.size(); i-- > 0;)
      if (a.mag_[i] != b.mag_[i]) return a.mag_[i] < b.mag_[i] ? -1 : 1;
    return 0;
  }
  static BigInt add_mag(const BigInt& a, const BigInt& b) {
    BigInt r;
    r.mag_.assign(std::max(a.mag_.size(), b.mag_.size()) + 1, 0);
    uint64_t carry = 0;
    for (size_t i = 0; i + 1 < r.mag_.size(); ++i) {
      const uint64_t t = uint64_t(i < a.mag_.size() ? a.mag_[i] : 0) + (i < b.mag_.size() ? b.mag_[i] : 0) + carry;
      r.mag_[i] = uint32_t(t);
      carry = t >> 32;
    }
    r.mag_.back() = uint32_t(carry);
    return r;
  }
  static BigInt sub_mag(const BigInt& a, const BigInt& b) {  // |a| >= |b|
    BigInt r;
    r.mag_.assign(a.mag_.size(), 0);
    int64_t borrow = 0;
    for (size_t i = 0; i < a.mag_.size(); ++i) {
      int64_t t = int64_t(a.mag_[i]) - (i < b.mag_.size() ? b.mag_[i] : 0) - borrow;
      borrow = t < 0;
      if (t < 0) t += int64_t(1) << 32;
      r.mag_[i] = uint32_t(t);
    }
    return r;
  }
  void trim() {
    while (!mag_.empty() && mag_.back() == 0) mag_.pop_back();
    if (mag_.empty()) neg_ = false;
  }

  bool neg_ = false;
  std::vector<uint32_t> mag_;  // magnitude, 32 bits a limb, least significant first
};

}  // namespace rs::prec
