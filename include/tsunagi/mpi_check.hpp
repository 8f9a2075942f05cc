#pragma once
// Every MPI return code is checked: a failure throws with the call and the error string.
#include <mpi.h>

#include <stdexcept>
#include <string>

namespace tsunagi {
[[noreturn]] inline void mpiFailed(int code, const char* call, const char* file, int line) {
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(code, text, &len);
  throw std::runtime_error(std::string("MPI call failed: ") + call + " at " + file + ":" +
                           std::to_string(line) + ": " + std::string(text, static_cast<std::size_t>(len)));
}
}  // namespace tsunagi

#define TSUNAGI_MPI(call)                                                        \
  do {                                                                           \
    const int tsunagi_mpi_rc_ = (call);                                          \
    if (tsunagi_mpi_rc_ != MPI_SUCCESS) ::tsunagi::mpiFailed(tsunagi_mpi_rc_, #call, __FILE__, __LINE__); \
  } while (0)
