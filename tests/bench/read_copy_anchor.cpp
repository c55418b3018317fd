// read_copy_anchor: the floor of a model load, as a whole process: reads FILE into fresh memory
// (default-initialised, no zero-fill) and copies it once into more fresh memory, then exits. scripts/bench
// times it beside `quatview info FILE --no-levels`, both from fork to exit and under the same
// GLIBC_TUNABLES, so the two pay the same process start and the same page size for their first touches.
// Not a Google Benchmark: its figure is one process, like the load it anchors.
#include <cstdio>
#include <cstring>
#include <memory>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "fileio/regular_file.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: read_copy_anchor FILE\n");
    return 2;
  }
  struct stat info {};
  const qv::Expected<int> fd = qv::open_regular_file(argv[1], &info);
  if (!fd) {
    std::fprintf(stderr, "read_copy_anchor: %s: %s\n", argv[1], fd.error().message.c_str());
    return 2;
  }
  const auto size = static_cast<std::size_t>(info.st_size);
  const std::unique_ptr<unsigned char[]> read(new unsigned char[size]);
  const long long got = qv::read_fully(*fd, read.get(), size);
  ::close(*fd);
  if (got < 0 || static_cast<std::size_t>(got) != size) {
    std::fprintf(stderr, "read_copy_anchor: %s: short read\n", argv[1]);
    return 2;
  }
  const std::unique_ptr<unsigned char[]> copy(new unsigned char[size]);
  std::memcpy(copy.get(), read.get(), size);
  // A checksum of the copy keeps the compiler from dropping it.
  unsigned sum = 0;
  for (std::size_t i = 0; i < size; i += 4096) sum += copy[i];
  std::printf("%zu bytes read and copied (checksum %u)\n", size, sum);
  return 0;
}
