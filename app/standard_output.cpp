#include "standard_output.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <exception>
#include <iostream>

#include "exit_codes.hpp"
#include "fdcmac/io/atomic_file.hpp"

namespace fdcmac::cli {

std::atomic<int> g_first_error{0};

void remember_write_error(int err) {
  int none = 0;
  g_first_error.compare_exchange_strong(none, err);
}

void write_err(const std::string& text) noexcept {
  const int saved = errno;
  if (std::fwrite(text.data(), 1, text.size(), stderr) == text.size()) std::fflush(stderr);
  std::clearerr(stderr);  // a later line may still get through (a pipe read again)
  errno = saved;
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
  print_err("fdcmac: error: cannot write to standard output: {}\n", why);
  return status == kExitOk ? kExitFailure : status;
}

int print_or_write(const std::string& out, const std::string& text) {
  if (out.empty()) {
    print_out("{}", text);
    flush_out();
    return kExitOk;
  }
  try {
    write_file_atomically(out, text);
  } catch (const std::exception& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace fdcmac::cli
