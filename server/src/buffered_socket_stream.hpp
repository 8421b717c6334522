// A cpp-httplib Stream over a connected socket whose request bytes were read ahead by the
// connection front: reads serve those bytes first, then wait on the socket at most read_timeout;
// each write waits at most write_timeout for the peer to take the bytes.
#pragma once

#include <httplib.h>

#include <chrono>
#include <string>

namespace swingfree::server {

class BufferedSocketStream : public httplib::Stream {
 public:
  BufferedSocketStream(int fd, std::string read_ahead, std::chrono::milliseconds read_timeout,
                       std::chrono::milliseconds write_timeout);

  bool is_readable() const override;
  bool is_writable() const override;
  ssize_t read(char* ptr, size_t size) override;
  ssize_t write(const char* ptr, size_t size) override;
  void get_remote_ip_and_port(std::string& ip, int& port) const override;
  void get_local_ip_and_port(std::string& ip, int& port) const override;
  int socket() const override { return fd_; }

 private:
  int fd_;
  std::string buffer_;
  std::size_t offset_{0};
  std::chrono::milliseconds read_timeout_;
  std::chrono::milliseconds write_timeout_;
};

// The numeric address of fd's peer, empty when unknown.
std::string remote_address(int fd);

// Waits up to timeout for fd to become readable (POLLIN) or writable (POLLOUT).
bool wait_for(int fd, short events, std::chrono::milliseconds timeout);

}  // namespace swingfree::server
