#include "cosim/lcm_channel_filter.h"

#include <cstdint>
#include <stdexcept>

namespace aerocosim {

namespace {

// A UDP socket's filter sees the datagram from its UDP header on: the LCM payload begins at
// byte 8, its channel name at byte 16 of the packet; BPF_LEN is the packet's length.
constexpr uint32_t kUdpHeader = 8;
constexpr uint32_t kChannelAt = kUdpHeader + 8;
constexpr uint32_t kMagicShort = 0x4c433032;  // "LC02"
constexpr uint32_t kMagicLong = 0x4c433033;   // "LC03"
constexpr uint32_t kPass = 0xffffffffu;       // keep the whole datagram
constexpr uint32_t kDrop = 0;

sock_filter stmt(uint16_t code, uint32_t k) { return BPF_STMT(code, k); }
sock_filter jump(uint16_t code, uint32_t k, uint8_t jt, uint8_t jf) { return BPF_JUMP(code, k, jt, jf); }

/// Big-endian word of `n` bytes (1, 2 or 4) of s from byte i (BPF loads in network order).
uint32_t bytesAt(const std::string& s, std::size_t i, std::size_t n) {
  uint32_t w = 0;
  for (std::size_t j = 0; j < n; ++j) w = (w << 8) | static_cast<unsigned char>(s[i + j]);
  return w;
}

/// One candidate: "the packet is long enough and holds `bytes` at the channel's place". Its
/// instructions end with a pass; every failed test jumps past the block to the next candidate.
/// The length test comes first: a load beyond the packet's end would end the whole program
/// with a drop, before the other candidates were tried.
std::vector<sock_filter> candidate(const std::string& bytes) {
  std::vector<sock_filter> tests;
  // A = needed length; "if A > X (the packet's length) go to the next candidate".
  tests.push_back(stmt(BPF_LD | BPF_IMM, kChannelAt + static_cast<uint32_t>(bytes.size())));
  tests.push_back(jump(BPF_JMP | BPF_JGT | BPF_X, 0, 0xff, 0));  // jt patched below
  for (std::size_t i = 0; i < bytes.size();) {
    const std::size_t left = bytes.size() - i;
    const std::size_t n = left >= 4 ? 4 : left >= 2 ? 2 : 1;
    const uint16_t size = n == 4 ? BPF_W : n == 2 ? BPF_H : BPF_B;
    tests.push_back(stmt(BPF_LD | size | BPF_ABS, kChannelAt + static_cast<uint32_t>(i)));
    tests.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, bytesAt(bytes, i, n), 0, 0xff));  // jf patched below
    i += n;
  }
  tests.push_back(stmt(BPF_RET | BPF_K, kPass));
  if (tests.size() > 255) throw std::invalid_argument("a channel name too long for the kernel filter: " + bytes);
  // Patch every failure to land just after the block (the next candidate or the final drop).
  for (std::size_t i = 0; i + 1 < tests.size(); ++i) {
    const auto to_end = static_cast<uint8_t>(tests.size() - i - 1);  // offsets count from the next instruction
    if (tests[i].code == (BPF_JMP | BPF_JGT | BPF_X)) tests[i].jt = to_end;
    if (tests[i].code == (BPF_JMP | BPF_JEQ | BPF_K)) tests[i].jf = to_end;
  }
  return tests;
}

}  // namespace

std::vector<sock_filter> lcmChannelFilter(const LcmChannelSelection& selection) {
  std::vector<sock_filter> p;
  if (selection.everything) {
    p.push_back(stmt(BPF_RET | BPF_K, kPass));
    return p;
  }
  // X = the packet's length; A = the magic word (a packet too short for it is dropped).
  p.push_back(stmt(BPF_LDX | BPF_W | BPF_LEN, 0));
  p.push_back(stmt(BPF_LD | BPF_W | BPF_ABS, kUdpHeader));
  p.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, kMagicLong, 0, 1));
  p.push_back(stmt(BPF_RET | BPF_K, kPass));
  p.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, kMagicShort, 1, 0));
  p.push_back(stmt(BPF_RET | BPF_K, kDrop));
  for (const auto& name : selection.exact) {
    const auto block = candidate(name + std::string(1, '\0'));  // the terminator: a whole name
    p.insert(p.end(), block.begin(), block.end());
  }
  for (const auto& prefix : selection.prefixes) {
    const auto block = candidate(prefix);
    p.insert(p.end(), block.begin(), block.end());
  }
  p.push_back(stmt(BPF_RET | BPF_K, kDrop));
  if (p.size() > BPF_MAXINSNS) throw std::invalid_argument("too many channels for the kernel filter");
  return p;
}

bool literalPrefixOf(const std::string& regex, std::string& prefix) {
  if (regex.size() < 2 || regex.compare(regex.size() - 2, 2, ".*") != 0) return false;
  const std::string head = regex.substr(0, regex.size() - 2);
  for (char c : head)
    if (std::string("\\^$.|?*+()[]{}").find(c) != std::string::npos) return false;
  prefix = head;
  return true;
}

}  // namespace aerocosim
