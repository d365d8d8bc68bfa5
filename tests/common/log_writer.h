#pragma once
// A hand-made game log for the tests: LCM messages written with lcm::LogFile (the format the bus
// master writes), each stamped with a simulated time. tests/bench (audit, diff) write their logs
// with it.
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rcll::test {

class LogWriter {
 public:
  explicit LogWriter(std::string path) : path_(std::move(path)), f_(std::make_unique<lcm::LogFile>(path_, "w")) {}
  /// One event on `channel` at simulated time t_s (seconds).
  template <class T>
  LogWriter& add(const std::string& channel, double t_s, const T& m) {
    std::vector<uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(b.data(), 0, static_cast<int>(b.size()));
    lcm::LogEvent ev{};
    ev.eventnum = n_++;
    ev.timestamp = static_cast<int64_t>(t_s * 1e6);
    ev.channel = channel;
    ev.datalen = static_cast<int32_t>(b.size());
    ev.data = b.data();
    f_->writeEvent(&ev);
    return *this;
  }
  /// Closes the file (no more events); its path.
  const std::string& close() {
    f_.reset();
    return path_;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<lcm::LogFile> f_;
  int64_t n_ = 0;
};

}  // namespace rcll::test
