// libFuzzer target, not run by ctest (option MTC_FUZZ_TORCH): libtorch's archive loader, what
// rl/checkpoint.cpp's archive_of hands a checkpoint's payload to. It fuzzes libtorch, not mtc:
// libtorch is Debian's g++ build, without coverage, so mutations are blind, and its headers
// build under clang-14 only as C++17, so mtc's C++20 loader cannot be compiled here. What it
// checks is the contract archive_of relies on: a damaged archive ends in an exception
// (std::exception), never a crash. It found that the exception is not always a c10::Error.
#include <torch/serialize/input-archive.h>

#include <cstddef>
#include <cstdint>
#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(reinterpret_cast<const char*>(data), size);
  } catch (const std::exception&) {
  }  // a crash or sanitizer report inside libtorch stops the fuzzer
  return 0;
}
