#include "standard_output.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <iostream>

#include "exit_codes.hpp"

namespace fdcmac::cli {

std::atomic<int> g_first_error{0};

void remember_write_error(int err) {
  int none = 0;
  g_first_error.compare_exchange_strong(none, err);
}

void flush_out() {
  if (std::fflush(stdout) != 0) remember_write_error(errno);
}

int check_standard_output(int status) {
  errno = 0;
  std::cout.flush();  // synchronised with stdio: flushes stdout, too
  int err = errno;
  const bool flushed = std::fflush(stdout) == 0;
  if (err == 0) err = errno;
  if (flushed && !std::ferror(stdout) && std::cout.good()) return status;
  if (err == 0) err = g_first_error.load();
  const std::string why = err != 0 ? std::strerror(err) : "write error";
  std::fprintf(stderr, "fdcmac: error: cannot write to standard output: %s\n", why.c_str());
  return status == kExitOk ? kExitFailure : status;
}

}  // namespace fdcmac::cli
