#pragma once
/// @file
/// A raw datagram to a udpm URL's group and port, as any program on the host can send: for the
/// tests that feed the bus what no LCM library would.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>

#include "cosim/udpm_transport.h"

namespace aerocosim {

inline void sendRawDatagram(const std::string& url, const std::string& bytes) {
  const UdpmAddress a = parseUdpmUrl(url);
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  unsigned char ttl = 0;  // never off the host
  setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof(ttl));
  sockaddr_in dest{};
  dest.sin_family = AF_INET;
  dest.sin_port = htons(a.port);
  dest.sin_addr = a.group;
  sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&dest), sizeof(dest));
  close(fd);
}

}  // namespace aerocosim
