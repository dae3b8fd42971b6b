#include "cosim/name_keeping_decode.h"

#include <cstring>
#include <string>

namespace aerocosim {
namespace {

/// lcm's __int32_t_decode_array / __int64_t_decode_array (same checks, same values) with one
/// load and a byte swap per element instead of byte-by-byte shifts.
int decodeInt32(const void* buf, int pos, int maxlen, int32_t* v) {
  if (maxlen < 4) return -1;
  uint32_t u;
  std::memcpy(&u, static_cast<const char*>(buf) + pos, 4);
  if constexpr (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) u = __builtin_bswap32(u);
  *v = static_cast<int32_t>(u);
  return 4;
}
int decodeInt64s(const void* buf, int pos, int maxlen, int64_t* v, int n) {
  const int total = 8 * n;
  if (maxlen < total) return -1;
  const char* p = static_cast<const char*>(buf) + pos;
  for (int i = 0; i < n; ++i) {
    uint64_t u;
    std::memcpy(&u, p + 8 * i, 8);
    if constexpr (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__) u = __builtin_bswap64(u);
    v[i] = static_cast<int64_t>(u);
  }
  return total;
}

/// lcm-gen's string element: int32 length (with the NUL), then the bytes; the string gets
/// length - 1 of them. Returns the bytes read or -1, as the generated code's steps do.
int decodeName(std::string& s, const void* buf, int pos, int maxlen) {
  int32_t len;
  const int tlen = decodeInt32(buf, pos, maxlen, &len);
  if (tlen < 0) return tlen;
  if (len > maxlen - tlen) return -1;
  const char* p = static_cast<const char*>(buf) + pos + tlen;
  // A length of 0 or below makes assign() throw, as in the generated code (never compared).
  const auto n = static_cast<std::string::size_type>(len - 1);
  if (!(len >= 1 && s.size() == n && std::memcmp(s.data(), p, n) == 0)) s.assign(p, n);
  return tlen + len;
}

/// The generated `string channel[n_channels]; int64_t last_seq[n_channels];` pair.
int decodeNamesAndSeqs(int32_t n, std::vector<std::string>& names, std::vector<int64_t>& seqs, const void* buf, int pos,
                       int maxlen) {
  const int start = pos;
  names.resize(n);
  for (int a = 0; a < n; ++a) {
    const int tlen = decodeName(names[a], buf, pos, maxlen - (pos - start));
    if (tlen < 0) return tlen;
    pos += tlen;
  }
  if (n) {
    seqs.resize(n);
    const int tlen = decodeInt64s(buf, pos, maxlen - (pos - start), &seqs[0], n);
    if (tlen < 0) return tlen;
    pos += tlen;
  }
  return pos - start;
}

}  // namespace

int decodeKeepingNames(tick_t& t, const void* buf, int maxlen) {
  int pos = 0, tlen;
  int64_t hash;
  tlen = __int64_t_decode_array(buf, pos, maxlen - pos, &hash, 1);
  if (tlen < 0) return tlen;
  pos += tlen;
  if (hash != tick_t::getHash()) return -1;
  tlen = t.header._decodeNoHash(buf, pos, maxlen - pos);
  if (tlen < 0) return tlen;
  pos += tlen;
  tlen = __int8_t_decode_array(buf, pos, maxlen - pos, &t.final_tick, 1);
  if (tlen < 0) return tlen;
  pos += tlen;
  tlen = decodeInt32(buf, pos, maxlen - pos, &t.n_channels);
  if (tlen < 0) return tlen;
  pos += tlen;
  tlen = decodeNamesAndSeqs(t.n_channels, t.channel, t.last_seq, buf, pos, maxlen - pos);
  if (tlen < 0) return tlen;
  return pos + tlen;
}

int decodeKeepingNames(done_t& d, const void* buf, int maxlen) {
  int pos = 0, tlen;
  int64_t hash;
  tlen = __int64_t_decode_array(buf, pos, maxlen - pos, &hash, 1);
  if (tlen < 0) return tlen;
  pos += tlen;
  if (hash != done_t::getHash()) return -1;
  tlen = d.header._decodeNoHash(buf, pos, maxlen - pos);
  if (tlen < 0) return tlen;
  pos += tlen;
  tlen = decodeName(d.participant, buf, pos, maxlen - pos);
  if (tlen < 0) return tlen;
  pos += tlen;
  tlen = decodeInt32(buf, pos, maxlen - pos, &d.n_channels);
  if (tlen < 0) return tlen;
  pos += tlen;
  tlen = decodeNamesAndSeqs(d.n_channels, d.channel, d.last_seq, buf, pos, maxlen - pos);
  if (tlen < 0) return tlen;
  return pos + tlen;
}

}  // namespace aerocosim
