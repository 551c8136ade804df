// Fuzz target: lola::FrameLogReader over any file. A damaged log may only be refused with
// std::runtime_error (frame_log.hpp); a crash, another exception, a record bigger than the file
// or an allocation beyond -malloc_limit_mb is a finding.
//
// The input becomes the file's contents through a memfd, read back by its /proc path: no disk.

#include "naokick/lola/frame_log.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_check.hpp"

using namespace naokick;

namespace {

/// An in-memory file the reader opens by name.
struct MemoryFile {
  int fd = memfd_create("fuzz-frame-log", 0);
  std::string path = "/proc/self/fd/" + std::to_string(fd);

  void write(const std::uint8_t* data, std::size_t size) const {
    fuzz::check(fd >= 0 && ftruncate(fd, 0) == 0, "memfd");
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = pwrite(fd, data + done, size - done, static_cast<off_t>(done));
      fuzz::check(n > 0, "memfd write");
      done += static_cast<std::size_t>(n);
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const MemoryFile file;
  file.write(data, size);
  try {
    lola::FrameLogReader reader(file.path);
    std::size_t bytes = 0;
    while (const auto record = reader.next()) {
      bytes += record->bytes.size();
      fuzz::check(bytes <= size, "records hold more bytes than the file");
      fuzz::check(record->direction == lola::Direction::Sensor ||
                      record->direction == lola::Direction::Actuator,
                  "a record's direction is neither sensor nor actuator");
    }
  } catch (const std::runtime_error&) {
    // the documented refusal of a damaged log
  }
  return 0;
}
