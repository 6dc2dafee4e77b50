// libFuzzer target for the OBJ reader (ira/mesh/obj_io.h). For any input, readObjFromMemory must
// return a value or an error without crashing or undefined behaviour (ASan + UBSan), and every
// mesh it accepts must pass Mesh::validate() and survive writeObjToString + readObjFromMemory
// bit for bit; the written text must also be a fixed point of write(read(text)).
// Build and run: see fuzz/CMakeLists.txt.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "ira/mesh/mesh_difference.h"
#include "ira/mesh/obj_io.h"

namespace {

using ira::mesh::Mesh;

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "ira_fuzz_obj_reader: %s: %s\n", what, detail.c_str());
  __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ira::Expected<Mesh> mesh = ira::mesh::readObjFromMemory(text, "fuzz.obj");
  if (!mesh.ok()) {
    // Errors must name the source.
    if (mesh.error().file() != "fuzz.obj" || mesh.error().what().empty()) {
      fail("error without file or message", mesh.error().message());
    }
    return 0;
  }
  if (ira::Status valid = mesh->validate(); !valid.ok()) fail("accepted an invalid mesh", valid.error().message());

  ira::Expected<std::string> written = ira::mesh::writeObjToString(*mesh);
  if (!written.ok()) fail("cannot write what was read", written.error().message());
  ira::Expected<Mesh> again = ira::mesh::readObjFromMemory(*written, "fuzz-written.obj");
  if (!again.ok()) fail("cannot read what was written", again.error().message() + "\n" + *written);
  if (const std::string d = ira::mesh::meshDifference(*mesh, *again); !d.empty()) fail(d.c_str(), *written);
  ira::Expected<std::string> rewritten = ira::mesh::writeObjToString(*again);
  if (!rewritten.ok() || *rewritten != *written) fail("written text is not a fixed point", *written);
  return 0;
}
