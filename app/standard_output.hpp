// Standard output that cannot fail silently or crash the program: a full disk (`> /dev/full`)
// or another write error. fmt::print throws from the middle of a run (a worker thread's
// progress line) once the buffer cannot be written, and a short output fails only at exit,
// unseen. So lines go out with fwrite, whose error stays in ferror(stdout), and main checks
// stdout once, after the command: flushed, or exit 1 with the reason on stderr.
#pragma once

#include <cerrno>
#include <cstdio>
#include <string>
#include <utility>

#include <fmt/format.h>

namespace fdcmac::cli {

void remember_write_error(int err);  // the first one is kept

template <typename... T>
void print_out(fmt::format_string<T...> format, T&&... args) {
  const std::string text = fmt::format(format, std::forward<T>(args)...);
  // stdio discards the buffer of a failed write: keep its errno for the message at the end.
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) remember_write_error(errno);
}

// A line for standard error (errors, progress) that cannot throw or crash: fmt::print(stderr)
// throws std::system_error once stderr is full (`2>/dev/full`) or closed (`2>&-`), which inside
// a catch handler or a progress thread ends in std::terminate (exit 134). The message is written
// with fwrite and flushed; a write that fails is dropped, and the command's exit status stays
// the one it was going to return.
void write_err(const std::string& text) noexcept;

template <typename... T>
void print_err(fmt::format_string<T...> format, T&&... args) noexcept {
  try {
    write_err(fmt::format(format, std::forward<T>(args)...));
  } catch (...) {  // formatting itself (bad_alloc): nothing can be said
  }
}

// Flushes stdout now (progress lines), keeping a failure's errno for the end.
void flush_out();

// Flushes stdout (and std::cout, used by CLI11's help); on a write error prints
// "fdcmac: error: cannot write to standard output: <errno text>" to stderr and returns
// kExitFailure when `status` was kExitOk; otherwise returns `status`.
int check_standard_output(int status);

// A command's report: on standard output when `out` is empty, else written atomically to `out`.
// Returns kExitOk, or kExitFailure (the error printed) when the file cannot be written.
int print_or_write(const std::string& out, const std::string& text);

}  // namespace fdcmac::cli
