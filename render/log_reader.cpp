#include "render/log_reader.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace rcll::render {
namespace {
constexpr uint32_t kSync = 0xEDA1DA01u;
constexpr size_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;

uint64_t be(const uint8_t* p, int n) {
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}
}  // namespace

LogError::LogError(const std::string& file, uint64_t offset, const std::string& what)
    : std::runtime_error(file + ": byte " + std::to_string(offset) + ": " + what), file_(file), offset_(offset) {}

LogReader::LogReader(const std::string& path) : path_(path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw LogError(path, 0, std::string("cannot open log: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw LogError(path, 0, "is a directory, not a game log");
  f_ = std::fopen(path.c_str(), "rb");
  if (!f_) throw LogError(path, 0, std::string("cannot open log: ") + std::strerror(errno));
}

LogReader::~LogReader() {
  if (f_) std::fclose(f_);
}

LogReader::Status LogReader::next(LogRecord& r) {
  if (need_seek_) {  // after an End or Partial: the file may have grown since
    std::clearerr(f_);
    if (std::fseek(f_, long(offset_), SEEK_SET) != 0) throw LogError(path_, offset_, "cannot seek in log");
  }
  need_seek_ = true;
  uint8_t h[kHeaderBytes];
  const size_t got = std::fread(h, 1, kHeaderBytes, f_);
  if (got == 0) {
    partial_need_ = 0;
    return Status::End;
  }
  // A foreign file shows itself in its first bytes, complete header or not.
  const size_t sync_bytes = got < 4 ? got : 4;
  for (size_t i = 0; i < sync_bytes; ++i)
    if (h[i] != uint8_t(kSync >> (24 - 8 * i))) {
      if (events_ == 0 && offset_ == 0) throw LogError(path_, 0, "not an LCM game log (no event sync word 0xEDA1DA01)");
      throw LogError(path_, offset_, "corrupt log: no event sync word after event " + std::to_string(events_));
    }
  if (got < kHeaderBytes) {
    partial_need_ = kHeaderBytes;
    return Status::Partial;
  }
  const int64_t ts = int64_t(be(h + 12, 8));
  const uint32_t clen = uint32_t(be(h + 20, 4)), dlen = uint32_t(be(h + 24, 4));
  if (clen == 0 || clen > kMaxChannelBytes)
    throw LogError(path_, offset_, "corrupt log: channel name of " + std::to_string(clen) + " bytes");
  if (dlen > kMaxEventBytes) throw LogError(path_, offset_, "corrupt log: event of " + std::to_string(dlen) + " bytes");
  if (ts < 0 || ts < last_ts_)
    throw LogError(path_, offset_, "corrupt log: timestamp " + std::to_string(ts) + " us goes back in time");
  r.channel.resize(clen);
  r.data.resize(dlen);
  if (std::fread(r.channel.data(), 1, clen, f_) != clen || (dlen && std::fread(r.data.data(), 1, dlen, f_) != dlen)) {
    partial_need_ = kHeaderBytes + clen + dlen;
    return Status::Partial;
  }
  for (unsigned char c : r.channel)
    if (c < 0x20 || c > 0x7e) throw LogError(path_, offset_ + 28, "corrupt log: channel name is not printable");
  r.offset = offset_;
  r.timestamp_us = ts;
  last_ts_ = ts;
  offset_ += kHeaderBytes + clen + dlen;
  ++events_;
  partial_need_ = 0;
  need_seek_ = false;
  return Status::Event;
}

void LogReader::fail_incomplete() const {
  if (events_ == 0 && partial_need_ == 0) throw LogError(path_, 0, "empty game log (no events)");
  throw LogError(path_, offset_,
                 "truncated log: event " + std::to_string(events_) + " needs " + std::to_string(partial_need_) +
                     " bytes from here, the file ends first");
}

void read_game_log(const std::string& path, const std::function<bool(const LogRecord&)>& fn) {
  LogReader rd(path);
  LogRecord r;
  for (;;) {
    const LogReader::Status s = rd.next(r);
    if (s == LogReader::Status::Event) {
      if (!fn(r)) return;
      continue;
    }
    if (s == LogReader::Status::Partial || rd.events() == 0) rd.fail_incomplete();
    return;
  }
}

}  // namespace rcll::render
