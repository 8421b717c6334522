#include "buffered_socket_stream.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace swingfree::server {

namespace {

// The numeric address and port of a socket address.
void address_of(const sockaddr_storage& addr, std::string& ip, int& port) {
  char text[INET6_ADDRSTRLEN] = {};
  if (addr.ss_family == AF_INET) {
    const auto& a = reinterpret_cast<const sockaddr_in&>(addr);
    inet_ntop(AF_INET, &a.sin_addr, text, sizeof text);
    port = ntohs(a.sin_port);
  } else if (addr.ss_family == AF_INET6) {
    const auto& a = reinterpret_cast<const sockaddr_in6&>(addr);
    inet_ntop(AF_INET6, &a.sin6_addr, text, sizeof text);
    port = ntohs(a.sin6_port);
  }
  ip = text;
}

}  // namespace

std::string remote_address(int fd) {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  std::string ip;
  int port = 0;
  if (::getpeername(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0) address_of(addr, ip, port);
  return ip;
}

bool wait_for(int fd, short events, std::chrono::milliseconds timeout) {
  pollfd p{fd, events, 0};
  int r = 0;
  do {
    r = ::poll(&p, 1, static_cast<int>(timeout.count()));
  } while (r < 0 && errno == EINTR);
  return r > 0 && (p.revents & (events | POLLHUP | POLLERR)) != 0;
}

BufferedSocketStream::BufferedSocketStream(int fd, std::string read_ahead,
                                           std::chrono::milliseconds read_timeout,
                                           std::chrono::milliseconds write_timeout)
    : fd_(fd), buffer_(std::move(read_ahead)), read_timeout_(read_timeout),
      write_timeout_(write_timeout) {}

bool BufferedSocketStream::is_readable() const {
  return offset_ < buffer_.size() || wait_for(fd_, POLLIN, read_timeout_);
}

bool BufferedSocketStream::is_writable() const { return wait_for(fd_, POLLOUT, write_timeout_); }

ssize_t BufferedSocketStream::read(char* ptr, size_t size) {
  if (offset_ < buffer_.size()) {
    const std::size_t n = std::min(size, buffer_.size() - offset_);
    std::memcpy(ptr, buffer_.data() + offset_, n);
    offset_ += n;
    return static_cast<ssize_t>(n);
  }
  if (!wait_for(fd_, POLLIN, read_timeout_)) return -1;
  ssize_t n = 0;
  do {
    n = ::recv(fd_, ptr, size, MSG_DONTWAIT);
  } while (n < 0 && errno == EINTR);
  return n;
}

ssize_t BufferedSocketStream::write(const char* ptr, size_t size) {
  std::size_t sent = 0;
  while (sent < size) {
    const ssize_t n = ::send(fd_, ptr + sent, size - sent, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      // A peer that reads nothing for write_timeout loses the connection.
      if (!wait_for(fd_, POLLOUT, write_timeout_)) return -1;
    } else {
      return -1;
    }
  }
  return static_cast<ssize_t>(sent);
}

void BufferedSocketStream::get_remote_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  if (::getpeername(fd_, reinterpret_cast<sockaddr*>(&addr), &len) == 0) address_of(addr, ip, port);
}

void BufferedSocketStream::get_local_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) == 0) address_of(addr, ip, port);
}

}  // namespace swingfree::server
