// libFuzzer target: any file given to `bridgeinspect lines` must be read into a scan or a
// bi::InputError, and the scan it reads must go through perception (with every --expect kind
// and without one) and out as JSON, never a crash, a hang, undefined behaviour or another
// exception.
//
// The command's reader lives in the command's own file (readScan() in an unnamed namespace), so
// this target compiles that file into itself rather than a copy of the reader. The file
// registers its command with the CLI's registry, which is not linked here: the registerCommand
// below accepts the registration and does nothing with it.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#include "../apps/bridgeinspect/cmd_lines.cpp"

namespace bi::cli {
bool registerCommand(CommandSpec /*spec*/) { return true; }
}  // namespace bi::cli

namespace {

// readScan() takes a path, as the command does: one scratch file per process, removed at exit.
const std::string& scratchPath() {
  static const std::string path = [] {
    std::atexit([] { std::remove(scratchPath().c_str()); });
    return "/tmp/bi-lines-fuzz-" + std::to_string(getpid()) + ".json";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = scratchPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const bi::msg::LaserScan scan = readScan(path);
    bi::perception::Perception perception;
    for (int k = -1; k < bi::perception::kSurfaceKindCount; ++k) {
      const std::optional<SurfaceKind> kind =
          k < 0 ? std::nullopt : std::optional<SurfaceKind>(static_cast<SurfaceKind>(k));
      const auto& result = perception.processSingle(scan, kind);
      const bool vertical = kind && perception.config().expectation(*kind).primary ==
                                        bi::perception::ScanRole::kVertical;
      (void)resultJson(result, vertical).dump();
    }
  } catch (const bi::InputError&) {
    // Bad input, reported properly: what we want.
  }
  return 0;
}
