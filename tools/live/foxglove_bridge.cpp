#include "tools/live/foxglove_bridge.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <deque>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <lcm/lcm-cpp.hpp>

#include "cosim/channels.h"
#include "cosim/process_main.h"  // kDefaultLcmUrl
#include "cosim/run_log.h"       // decodeChecked
#include "tools/interchange/message_json.h"
#include "tools/interchange/scene_json.h"
#include "tools/run/launcher.h"  // executableDir

namespace aerocosim {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;
using Clock = std::chrono::steady_clock;

/// The protocol's name in the WebSocket handshake (Sec-WebSocket-Protocol).
constexpr const char* kSubprotocol = "foxglove.websocket.v1";
// Binary frames, server to client.
constexpr uint8_t kMessageData = 0x01;
constexpr uint8_t kTime = 0x02;
/// Frames a client may have waiting before its messages are dropped (a client that reads
/// slower than the run: the bridge and the run go on).
constexpr std::size_t kMaxQueuedFrames = 8192;
/// Messages liblcm may hold for the bridge between two turns of its loop.
constexpr int kLcmQueueMessages = 100000;
/// The clock is sent when simulation time has moved this much [ns].
constexpr int64_t kTimeStepNs = 10'000'000;

std::string littleEndian(uint64_t v, int bytes) {
  std::string s;
  for (int i = 0; i < bytes; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  return s;
}

class Bridge;

/// One client: its subscriptions and what is waiting to be sent to it (Beast allows one write
/// at a time).
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, Bridge& bridge) : ws_(std::move(socket)), bridge_(bridge) {}
  void start();
  void sendText(std::string text) { enqueue(std::move(text), false, true); }
  /// A message on channel `channel_id` to each of this client's subscriptions to it.
  void sendMessage(uint32_t channel_id, uint64_t time_ns, const std::string& payload);
  /// The clock: dropped, as messages are, for a client that cannot keep up.
  void sendTime(std::string frame) { enqueue(std::move(frame), true, false); }
  void close();
  int64_t dropped() const { return dropped_; }

 private:
  void sendTo(uint32_t subscription, uint64_t time_ns, const std::string& payload);
  void enqueue(std::string frame, bool binary, bool must);
  void writeNext();
  void readNext();
  void onRequest(const std::string& text);

  websocket::stream<beast::tcp_stream> ws_;
  Bridge& bridge_;
  beast::flat_buffer buffer_;
  std::deque<std::pair<std::string, bool>> queue_;  // frame, binary
  bool writing_ = false, open_ = false;
  std::map<uint32_t, uint32_t> subscriptions_;  // subscription id -> channel id
  int64_t dropped_ = 0;
};

class Bridge {
 public:
  Bridge(net::io_context& io, const FoxgloveBridgeOptions& o, lcm::LCM& lcm)
      : io_(io), acceptor_(io), lcm_fd_(io, ::dup(lcm.getFileno())), lcm_(lcm), options_(o), idle_timer_(io) {}

  /// Hears every channel of the bus (where the bus's namespace is: before listen()).
  void subscribe() {
    // liblcm keeps 30 messages per subscription by default and drops the rest: a run's tick
    // publishes more than that at once.
    lcm_.subscribeFunction(".*", &Bridge::onLcm, this)->setQueueCapacity(kLcmQueueMessages);
  }

  /// Listens; false (and why on stderr) if the port cannot be had.
  bool listen() {
    beast::error_code ec;
    const tcp::endpoint at(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(options_.port));
    acceptor_.open(at.protocol(), ec);
    if (!ec) acceptor_.set_option(net::socket_base::reuse_address(true), ec);
    if (!ec) acceptor_.bind(at, ec);
    if (!ec) acceptor_.listen(net::socket_base::max_listen_connections, ec);
    if (ec) {
      std::cerr << "aerocosim foxglove: cannot listen on 127.0.0.1:" << options_.port << ": " << ec.message()
                << " (another bridge on that port? choose another --port)" << std::endl;
      return false;
    }
    accept();
    waitForLcm();
    watchIdle();
    return true;
  }

  void stop() {
    if (stopping_) return;
    stopping_ = true;
    beast::error_code ec;
    acceptor_.close(ec);
    lcm_fd_.cancel(ec);
    idle_timer_.cancel();
    for (auto& s : sessions_) s->close();
  }
  bool stopping() const { return stopping_; }
  void forget(Session* s) {
    for (auto it = sessions_.begin(); it != sessions_.end(); ++it)
      if (it->get() == s) {
        dropped_ += (*it)->dropped();
        sessions_.erase(it);
        break;
      }
  }

  /// What a client is told first: who we are, then every channel known so far.
  void greet(Session& s) {
    s.sendText(jsonText({{"op", "serverInfo"},
                         {"name", "aerocosim"},
                         {"capabilities", {"time"}},
                         {"supportedEncodings", nlohmann::json::array()},
                         {"metadata", {{"time", "simulation"}}},
                         {"sessionId", std::to_string(session_id_)}}));
    if (channels_.empty()) return;
    nlohmann::json all = nlohmann::json::array();
    for (const auto& [topic, c] : channels_) all.push_back(c.advertisement);
    s.sendText(jsonText({{"op", "advertise"}, {"channels", all}}));
  }
  bool knows(uint32_t channel_id) const { return channel(channel_id) != nullptr; }
  /// The channel's latest message (time, JSON), sent to a new subscriber at once: RUN_META
  /// comes once, before the client could subscribe to it.
  std::optional<std::pair<uint64_t, std::string>> latest(uint32_t channel_id) const {
    const Channel* c = channel(channel_id);
    if (!c || c->last_payload.empty()) return std::nullopt;
    return std::make_pair(c->last_time_ns, c->last_payload);
  }

  void summary() const {
    std::cerr << "aerocosim foxglove: " << forwarded_ << " messages served on " << next_id_ - 1 << " channels ("
              << runs_ << " runs) and " << scenes_ << " scenes of the vehicle on " << SceneJson::kChannel << ", "
              << missed_ << " lost on the bus (gaps in their sequence numbers), " << foreign_ << " of another run and "
              << undecodable_ << " of no aerocosim type left out, " << dropped_ << " dropped for slow clients"
              << std::endl;
  }

 private:
  struct Channel {
    uint32_t id = 0;
    nlohmann::json advertisement;
    uint64_t last_time_ns = 0;
    int64_t last_seq = -1;     ///< gaps in a channel's sequence numbers are datagrams the bus lost
    std::string last_payload;  ///< its latest message, for a client that subscribes later
  };

  const Channel* channel(uint32_t id) const {
    for (const auto& [topic, c] : channels_)
      if (c.id == id) return &c;
    return nullptr;
  }

  void accept() {
    acceptor_.async_accept(net::make_strand(io_), [this](beast::error_code ec, tcp::socket socket) {
      if (ec || stopping_) return;
      auto s = std::make_shared<Session>(std::move(socket), *this);
      sessions_.push_back(s);
      s->start();
      accept();
    });
  }

  void waitForLcm() {
    lcm_fd_.async_wait(net::posix::stream_descriptor::wait_read, [this](beast::error_code ec) {
      if (ec || stopping_) return;
      while (lcm_.handleTimeout(0) > 0) {
      }
      waitForLcm();
    });
  }

  void watchIdle() {
    idle_timer_.expires_after(std::chrono::milliseconds(200));
    idle_timer_.async_wait([this](beast::error_code ec) {
      if (ec || stopping_) return;
      if (options_.idle_stop_s > 0 && last_message_ &&
          std::chrono::duration<double>(Clock::now() - *last_message_).count() > options_.idle_stop_s) {
        stop();
        return;
      }
      watchIdle();
    });
  }

  static void onLcm(const lcm::ReceiveBuffer* rbuf, const std::string& channel, Bridge* self) {
    self->onMessage(channel, rbuf->data, static_cast<std::size_t>(rbuf->data_size));
  }

  void onMessage(const std::string& channel, const void* data, std::size_t size) {
    last_message_ = Clock::now();
    if (channel == channels::kRunMeta) {
      run_meta_t meta;
      if (decodeChecked(data, static_cast<int32_t>(size), meta) && meta.header.run_id != run_id_.value_or(0)) {
        // A new run: its channels are new ones (another vehicle names its state otherwise).
        if (!channels_.empty()) {
          nlohmann::json ids = nlohmann::json::array();
          for (const auto& [topic, c] : channels_) ids.push_back(c.id);
          broadcastText(jsonText({{"op", "unadvertise"}, {"channelIds", ids}}));
          channels_.clear();
        }
        to_json_.setRunMeta(meta);
        has_scene_ = scene_.setRunMeta(meta);
        run_id_ = meta.header.run_id;
        last_time_ns_ = -kTimeStepNs;
        ++runs_;
      }
    }
    const std::optional<JsonMessage> m = to_json_.translate(channel, data, size);
    if (!m) {
      ++undecodable_;
      return;
    }
    if (run_id_ && m->run_id != *run_id_) {
      ++foreign_;
      return;
    }
    const auto it = channels_.find(channel);
    if (it != channels_.end() && m->seq > it->second.last_seq + 1) missed_ += m->seq - it->second.last_seq - 1;
    serve(
        channel, m->schema_name, [&] { return to_json_.schemaText(channel, *m); }, m->sim_time_ns, m->seq,
        jsonText(m->value));
    ++forwarded_;
    // The 3D panel's picture of the vehicle, from its state (and what the drawing needs).
    if (!has_scene_) return;
    if (channel != channels::kPlantState) {
      scene_.onMessage(channel, data, size);
      return;
    }
    plant_state_t state;
    if (!decodeChecked(data, static_cast<int32_t>(size), state)) return;
    if (const auto scene = scene_.onPlantState(state)) {
      serve(SceneJson::kChannel, SceneJson::kSchemaName, &SceneJson::schemaText, m->sim_time_ns, ++scene_seq_,
            jsonText(*scene));
      ++scenes_;
    }
  }

  /// Advertises the topic the first time, keeps its latest message for later subscribers, moves
  /// the clock, and sends the message to every subscriber.
  void serve(const std::string& topic, const std::string& schema_name, const std::function<std::string()>& schema,
             int64_t sim_time_ns, int64_t seq, std::string payload) {
    auto it = channels_.find(topic);
    if (it == channels_.end()) {
      Channel c;
      c.id = next_id_++;
      c.advertisement = {{"id", c.id},         {"topic", topic},
                         {"encoding", "json"}, {"schemaName", schema_name},
                         {"schema", schema()}, {"schemaEncoding", "jsonschema"}};
      it = channels_.emplace(topic, c).first;
      broadcastText(jsonText({{"op", "advertise"}, {"channels", {c.advertisement}}}));
    }
    const auto t = static_cast<uint64_t>(std::max<int64_t>(sim_time_ns, 0));
    if (sim_time_ns >= last_time_ns_ + kTimeStepNs) {
      last_time_ns_ = sim_time_ns;
      const std::string frame = std::string(1, static_cast<char>(kTime)) + littleEndian(t, 8);
      for (auto& s : sessions_) s->sendTime(frame);
    }
    it->second.last_seq = std::max(it->second.last_seq, seq);
    it->second.last_payload = std::move(payload);
    it->second.last_time_ns = t;
    for (auto& s : sessions_) s->sendMessage(it->second.id, t, it->second.last_payload);
  }

  void broadcastText(const std::string& text) {
    for (auto& s : sessions_) s->sendText(text);
  }

  net::io_context& io_;
  tcp::acceptor acceptor_;
  net::posix::stream_descriptor lcm_fd_;
  lcm::LCM& lcm_;
  FoxgloveBridgeOptions options_;
  net::steady_timer idle_timer_;
  std::vector<std::shared_ptr<Session>> sessions_;
  std::map<std::string, Channel> channels_;
  uint32_t next_id_ = 1;
  MessageJson to_json_;
  SceneJson scene_;
  bool has_scene_ = false;
  int64_t scene_seq_ = -1, scenes_ = 0;
  std::optional<int64_t> run_id_;
  int64_t last_time_ns_ = -kTimeStepNs;
  std::optional<Clock::time_point> last_message_;
  const int64_t session_id_ = static_cast<int64_t>(::getpid());
  int64_t forwarded_ = 0, missed_ = 0, foreign_ = 0, undecodable_ = 0, dropped_ = 0, runs_ = 0;
  bool stopping_ = false;
};

void Session::start() {
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
    res.set(beast::http::field::sec_websocket_protocol, kSubprotocol);
    res.set(beast::http::field::server, "aerocosim foxglove");
  }));
  ws_.async_accept([self = shared_from_this()](beast::error_code ec) {
    if (ec) {
      self->bridge_.forget(self.get());
      return;
    }
    self->open_ = true;
    self->bridge_.greet(*self);
    self->readNext();
  });
}

void Session::enqueue(std::string frame, bool binary, bool must) {
  if (!open_) return;
  if (!must && queue_.size() >= kMaxQueuedFrames) {
    ++dropped_;
    return;
  }
  queue_.emplace_back(std::move(frame), binary);
  if (!writing_) writeNext();
}

void Session::sendMessage(uint32_t channel_id, uint64_t time_ns, const std::string& payload) {
  for (const auto& [sub, ch] : subscriptions_)
    if (ch == channel_id) sendTo(sub, time_ns, payload);
}

void Session::sendTo(uint32_t subscription, uint64_t time_ns, const std::string& payload) {
  enqueue(std::string(1, static_cast<char>(kMessageData)) + littleEndian(subscription, 4) + littleEndian(time_ns, 8) +
              payload,
          true, false);
}

void Session::writeNext() {
  if (queue_.empty()) {
    writing_ = false;
    return;
  }
  writing_ = true;
  ws_.binary(queue_.front().second);
  ws_.async_write(net::buffer(queue_.front().first), [self = shared_from_this()](beast::error_code ec, std::size_t) {
    self->queue_.pop_front();
    if (ec) {
      self->open_ = false;
      self->bridge_.forget(self.get());
      return;
    }
    self->writeNext();
  });
}

void Session::readNext() {
  ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
    if (ec) {  // closed by the client, or by stop()
      self->open_ = false;
      self->bridge_.forget(self.get());
      return;
    }
    self->onRequest(beast::buffers_to_string(self->buffer_.data()));
    self->buffer_.consume(self->buffer_.size());
    self->readNext();
  });
}

void Session::onRequest(const std::string& text) {
  // A client's request that is not what the protocol says is answered with a status warning
  // and otherwise ignored: a client never stops the bridge.
  auto warn = [&](const std::string& why) { sendText(jsonText({{"op", "status"}, {"level", 1}, {"message", why}})); };
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("op") || !j["op"].is_string())
    return warn("not a JSON request with an op");
  const std::string op = j["op"];
  if (op == "subscribe" && j.contains("subscriptions") && j["subscriptions"].is_array()) {
    for (const auto& s : j["subscriptions"]) {
      if (!s.is_object() || !s.contains("id") || !s["id"].is_number_unsigned() || !s.contains("channelId") ||
          !s["channelId"].is_number_unsigned()) {
        warn("subscribe: each subscription needs an unsigned id and channelId");
        continue;
      }
      const auto channel = s["channelId"].get<uint32_t>();
      if (!bridge_.knows(channel)) {
        warn("subscribe: no channel " + std::to_string(channel));
        continue;
      }
      const auto id = s["id"].get<uint32_t>();
      subscriptions_[id] = channel;
      if (const auto latest = bridge_.latest(channel)) sendTo(id, latest->first, latest->second);
    }
  } else if (op == "unsubscribe" && j.contains("subscriptionIds") && j["subscriptionIds"].is_array()) {
    for (const auto& id : j["subscriptionIds"])
      if (id.is_number_unsigned()) subscriptions_.erase(id.get<uint32_t>());
  } else {
    warn("op " + op + " is not served here (subscribe and unsubscribe are)");
  }
}

void Session::close() {
  if (!open_) return;
  open_ = false;
  ws_.async_close(websocket::close_code::going_away,
                  [self = shared_from_this()](beast::error_code) { self->bridge_.forget(self.get()); });
}

/// In a network namespace (by its path) until leave(); nothing when the path is empty.
struct NetnsVisit {
  int home = -1;
  std::string why;
  explicit NetnsVisit(const std::string& path) {
    if (path.empty()) return;
    home = ::open("/proc/self/ns/net", O_RDONLY | O_CLOEXEC);
    const int there = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (home < 0 || there < 0 || ::setns(there, CLONE_NEWNET) != 0) why = std::strerror(errno);
    if (there >= 0) ::close(there);
  }
  bool leave() {
    if (home < 0) return true;
    const bool ok = ::setns(home, CLONE_NEWNET) == 0;
    if (!ok) why = std::strerror(errno);
    ::close(home);
    home = -1;
    return ok;
  }
  ~NetnsVisit() { leave(); }
};

/// Whether 127.0.0.1:port can be listened on now (the bridge binds it as this does).
bool portIsFree(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(static_cast<uint16_t>(port));
  at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&at), sizeof(at)) == 0 && ::listen(fd, 1) == 0;
  ::close(fd);
  return free;
}

}  // namespace

FoxgloveCompanion::FoxgloveCompanion(int port, const std::string& url, const std::string& netns_path) {
  // A bridge already there would answer the probes below as if it were ours.
  if (!portIsFree(port))
    throw std::runtime_error("--foxglove " + std::to_string(port) + ": 127.0.0.1:" + std::to_string(port) +
                             " is in use (another bridge on that port? choose another)");
  std::vector<std::string> args = {
      executableDir() + "/aerocosim", "foxglove", "--port", std::to_string(port), "--lcm-url", url, "--idle-stop", "2"};
  if (!netns_path.empty()) args.insert(args.end(), {"--lcm-netns", netns_path});
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("--foxglove: cannot start the bridge: ") + std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // never outlives the run that started it
    std::vector<char*> a;
    for (auto& x : args) a.push_back(x.data());
    a.push_back(nullptr);
    ::execv(a[0], a.data());
    _exit(127);
  }
  pid_ = pid;
  // Until it listens (a client may connect from now on), or it gave up (the port is taken).
  for (int i = 0; i < 250; ++i) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      throw std::runtime_error("--foxglove " + std::to_string(port) +
                               ": the bridge could not serve ws://127.0.0.1:" + std::to_string(port) + " (exit " +
                               std::to_string(WEXITSTATUS(status)) + "; another bridge on that port? choose another)");
    }
    const int probe = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in at{};
    at.sin_family = AF_INET;
    at.sin_port = htons(static_cast<uint16_t>(port));
    at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool up = probe >= 0 && ::connect(probe, reinterpret_cast<sockaddr*>(&at), sizeof(at)) == 0;
    if (probe >= 0) ::close(probe);
    if (up) return;
    ::usleep(20000);
  }
}

FoxgloveCompanion::~FoxgloveCompanion() {
  if (pid_ < 0) return;
  for (int i = 0; i < 250; ++i) {  // its idle stop: 2 s after the last message
    if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
    ::usleep(20000);
  }
  ::kill(pid_, SIGTERM);
  ::waitpid(pid_, nullptr, 0);
}

int foxgloveBridgeCommand(const FoxgloveBridgeOptions& options) {
  if (options.port < 1 || options.port > 65535) {
    std::cerr << "aerocosim foxglove: --port " << options.port << ": give 1..65535" << std::endl;
    return 2;
  }
  const std::string url = options.lcm_url.empty() ? kDefaultLcmUrl : options.lcm_url;
  // The bus's sockets (liblcm's, and its receive thread) are made in the bus's namespace; the
  // WebSocket's, after the return, in ours.
  NetnsVisit visit(options.lcm_netns);
  if (!visit.why.empty()) {
    std::cerr << "aerocosim foxglove: --lcm-netns " << options.lcm_netns << ": " << visit.why << std::endl;
    return 2;
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::cerr << "aerocosim foxglove: cannot open the LCM URL " << url << std::endl;
    return 2;
  }
  net::io_context io;
  Bridge bridge(io, options, lcm);
  bridge.subscribe();
  if (!visit.leave()) {
    std::cerr << "aerocosim foxglove: cannot return to this process's network namespace: " << visit.why << std::endl;
    return 2;
  }
  if (!bridge.listen()) return 2;
  net::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](beast::error_code ec, int) {
    if (!ec) bridge.stop();
  });
  std::cerr << "aerocosim foxglove: serving " << url << " on ws://127.0.0.1:" << options.port
            << " (Foxglove: open connection, Foxglove WebSocket)" << std::endl;
  // After stop() the closes are answered or time out; the loop then runs out of work.
  net::steady_timer deadline(io);
  std::function<void()> watch = [&] {
    deadline.expires_after(std::chrono::milliseconds(100));
    deadline.async_wait([&](beast::error_code) {
      if (bridge.stopping()) {
        signals.cancel();
        deadline.expires_after(std::chrono::milliseconds(500));
        deadline.async_wait([&](beast::error_code) { io.stop(); });
        return;
      }
      watch();
    });
  };
  watch();
  io.run();
  bridge.summary();
  return 0;
}

}  // namespace aerocosim
