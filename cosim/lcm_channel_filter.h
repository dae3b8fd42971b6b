#pragma once
/// @file
/// A kernel-side filter for a UDP socket on an LCM multicast group: a classic BPF program
/// (SO_ATTACH_FILTER) that lets through only the datagrams a process reads, so the others
/// never wake it. On the wire (LCM's udpm, liblcm 1.3) a short message is
///   "LC02" | u32 sender seqno | channel name | '\0' | payload
/// and a fragment of a long one "LC03" | seqno | size | offset | u16 fragment no | u16 count |
/// (fragment 0 only: channel | '\0') | data.
/// The program passes a short message whose channel is one of the exact names or starts with
/// one of the prefixes, and every fragment (only the first one names its channel, and long
/// messages are rare: the run's metadata); it drops anything else, LCM-framed or not, as
/// liblcm itself drops datagrams nobody subscribed to and datagrams that are not LCM's.

#include <linux/filter.h>

#include <string>
#include <vector>

namespace aerocosim {

struct LcmChannelSelection {
  std::vector<std::string> exact;     ///< whole channel names
  std::vector<std::string> prefixes;  ///< names starting with these ("RESEND_" for "RESEND_.*")
  bool everything = false;            ///< a subscription the filter cannot express: pass all
};

/// The program for a selection (never empty: with nothing selected it drops every short message).
std::vector<sock_filter> lcmChannelFilter(const LcmChannelSelection& selection);

/// The literal prefix of an LCM channel regex of the form "LITERAL.*" (LITERAL free of regex
/// characters), or false if the regex is of another form (then it needs `everything`).
bool literalPrefixOf(const std::string& regex, std::string& prefix);

}  // namespace aerocosim
