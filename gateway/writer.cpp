#include "gateway/writer.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

namespace rcll::gateway {

SocketWriter::SocketWriter(std::size_t max_backlog) : max_backlog_(max_backlog), thread_([this] { run(); }) {}

SocketWriter::~SocketWriter() {
  {
    std::lock_guard<std::mutex> l(mu_);
    stop_ = true;
  }
  cv_.notify_one();
  thread_.join();
}

void SocketWriter::submit(Batch b) {
  if (b.empty()) return;
  {
    std::lock_guard<std::mutex> l(mu_);
    queue_.push_back(std::move(b));
  }
  cv_.notify_one();
}

std::vector<std::pair<int, SocketWriter::Failure>> SocketWriter::take_failures() {
  std::lock_guard<std::mutex> l(mu_);
  return std::exchange(failures_, {});
}

void SocketWriter::close_client(int fd) {
  {
    std::lock_guard<std::mutex> l(mu_);
    to_close_.push_back(fd);
  }
  cv_.notify_one();
}

void SocketWriter::run() {
  std::unique_lock<std::mutex> l(mu_);
  while (true) {
    // A client that does not read: try again every 5 ms until it reads or is dropped.
    const bool pending = !backlog_.empty();
    cv_.wait_for(l, std::chrono::milliseconds(pending ? 5 : 1000),
                 [this] { return stop_ || !queue_.empty() || !to_close_.empty(); });
    // Taken together: a client's bytes are always submitted before its close.
    std::vector<Batch> work = std::exchange(queue_, {});
    std::vector<int> closing = std::exchange(to_close_, {});
    const bool stop = stop_;
    l.unlock();
    for (auto& b : work) write_all(b);
    close(closing);
    write_tcp();
    l.lock();
    if (stop && queue_.empty() && to_close_.empty()) return;
  }
}

void SocketWriter::write_all(Batch& b) {
  for (auto& d : b.udp) {
    std::vector<mmsghdr> hdr(d.frames.size());
    std::vector<iovec> iov(d.frames.size());
    for (std::size_t i = 0; i < d.frames.size(); ++i) {
      iov[i] = {d.frames[i].data(), d.frames[i].size()};
      hdr[i] = {};
      hdr[i].msg_hdr.msg_name = &d.to;
      hdr[i].msg_hdr.msg_namelen = sizeof d.to;
      hdr[i].msg_hdr.msg_iov = &iov[i];
      hdr[i].msg_hdr.msg_iovlen = 1;
    }
    const int n = ::sendmmsg(d.fd, hdr.data(), static_cast<unsigned>(hdr.size()), MSG_DONTWAIT);
    if (n > 0) udp_sent_ += n;
  }
  for (auto& [fd, bytes] : b.tcp) {
    auto& q = backlog_[fd];
    if (q.empty()) {
      q = std::move(bytes);
      backlog_pos_[fd] = 0;
    } else {
      q.insert(q.end(), bytes.begin(), bytes.end());
    }
  }
}

void SocketWriter::write_tcp() {
  std::vector<std::pair<int, Failure>> failed;
  for (auto it = backlog_.begin(); it != backlog_.end();) {
    const int fd = it->first;
    auto& q = it->second;
    std::size_t& pos = backlog_pos_[fd];
    bool gone = false;
    while (pos < q.size()) {
      const ssize_t n = ::send(fd, q.data() + pos, q.size() - pos, MSG_DONTWAIT | MSG_NOSIGNAL);
      if (n <= 0) {
        gone = !(n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR));
        break;
      }
      pos += static_cast<std::size_t>(n);
    }
    if (!gone && q.size() - pos > max_backlog_) failed.push_back({fd, Failure::Slow});
    if (gone) failed.push_back({fd, Failure::Closed});
    if (gone || pos == q.size()) {  // done (or failed): forget the bytes
      backlog_pos_.erase(fd);
      it = backlog_.erase(it);
    } else {
      ++it;
    }
  }
  if (failed.empty()) return;
  std::lock_guard<std::mutex> l(mu_);
  failures_.insert(failures_.end(), failed.begin(), failed.end());
}

void SocketWriter::close(const std::vector<int>& fds) {
  for (int fd : fds) {
    backlog_.erase(fd);
    backlog_pos_.erase(fd);
    ::close(fd);
  }
}

}  // namespace rcll::gateway
