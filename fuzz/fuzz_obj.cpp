// libFuzzer target: read_obj_buffer on arbitrary bytes (see fuzz_common.h, scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  orb::fuzz::exercise([&] {
    return orb::read_obj_buffer(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.obj");
  });
  return 0;
}
