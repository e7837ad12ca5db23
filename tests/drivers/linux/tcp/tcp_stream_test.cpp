// The TCP byte stream over the loopback interface: real sockets, both ends in this process.
#include "suitkf/linux/tcp/tcp_stream.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "suitkf/linux/tcp/tcp_listener.hpp"

namespace suitkf::linux_tcp {
namespace {

using hal::IoStatus;

struct Pair {
  TcpListener listener;
  TcpStream client;
  TcpStream server;
};

void connect_pair(Pair* p) {
  ASSERT_EQ(p->listener.listen("127.0.0.1", 0), IoStatus::kOk);
  ASSERT_NE(p->listener.port(), 0);
  ASSERT_EQ(p->client.connect("127.0.0.1", p->listener.port(), 1000), IoStatus::kOk);
  ASSERT_EQ(p->listener.accept(&p->server, 1000), IoStatus::kOk);
}

std::string read_exactly(TcpStream& s, size_t n) {
  std::string out;
  uint8_t buf[4096];
  while (out.size() < n) {
    const hal::IoResult r = s.read(buf, sizeof(buf), 1000);
    if (!r.ok()) break;
    out.append(reinterpret_cast<char*>(buf), r.bytes);
  }
  return out;
}

TEST(TcpStream, BytesCrossBothWays) {
  Pair p;
  connect_pair(&p);
  const std::string hello = "hello from the host";
  EXPECT_EQ(
      p.client.write(reinterpret_cast<const uint8_t*>(hello.data()), hello.size(), 100).status,
      IoStatus::kOk);
  EXPECT_EQ(read_exactly(p.server, hello.size()), hello);
  std::string big(1 << 20, '\0');
  for (size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7);
  // 1 MiB does not fit the socket buffers: the write must wait for the reader, so read on the way.
  size_t sent = 0;
  std::string got;
  uint8_t buf[65536];
  while (got.size() < big.size()) {
    if (sent < big.size()) {
      const hal::IoResult w = p.server.write(reinterpret_cast<const uint8_t*>(big.data()) + sent,
                                             std::min<size_t>(65536, big.size() - sent), 10);
      sent += w.bytes;
    }
    const hal::IoResult r = p.client.read(buf, sizeof(buf), 10);
    if (r.ok()) got.append(reinterpret_cast<char*>(buf), r.bytes);
  }
  EXPECT_EQ(got, big);
}

TEST(TcpStream, ReadTimesOutWhenNothingArrives) {
  Pair p;
  connect_pair(&p);
  uint8_t b;
  EXPECT_EQ(p.client.read(&b, 1, 20).status, IoStatus::kTimeout);
  EXPECT_TRUE(p.client.is_open());
}

TEST(TcpStream, PeerCloseIsADisconnectAndReconnectWorks) {
  Pair p;
  connect_pair(&p);
  p.server.close();
  uint8_t b;
  EXPECT_EQ(p.client.read(&b, 1, 1000).status, IoStatus::kDisconnected);
  EXPECT_FALSE(p.client.is_open());
  EXPECT_EQ(p.client.write(&b, 1, 10).status, IoStatus::kDisconnected);
  ASSERT_EQ(p.client.reconnect(1000), IoStatus::kOk);
  ASSERT_EQ(p.listener.accept(&p.server, 1000), IoStatus::kOk);
  const uint8_t x = 0x5A;
  EXPECT_EQ(p.server.write(&x, 1, 100).status, IoStatus::kOk);
  ASSERT_EQ(p.client.read(&b, 1, 1000).status, IoStatus::kOk);
  EXPECT_EQ(b, 0x5A);
}

TEST(TcpStream, NobodyListeningIsNotFoundAndABadHostIsAnArgumentError) {
  TcpListener l;
  ASSERT_EQ(l.listen("127.0.0.1", 0), IoStatus::kOk);
  const uint16_t port = l.port();
  l.close();  // the port is now closed: connection refused
  TcpStream s;
  EXPECT_EQ(s.connect("127.0.0.1", port, 500), IoStatus::kNotFound);
  EXPECT_EQ(s.connect("no such host.invalid", 1, 500), IoStatus::kInvalidArgument);
  TcpListener taken;
  ASSERT_EQ(taken.listen("127.0.0.1", 0), IoStatus::kOk);
  TcpListener second;
  EXPECT_EQ(second.listen("127.0.0.1", taken.port()), IoStatus::kBusy);
}

}  // namespace
}  // namespace suitkf::linux_tcp
