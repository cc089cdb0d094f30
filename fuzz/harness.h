// What each fuzz target does with one input, shared by the libFuzzer executables
// (fuzz/*_fuzz.cpp, `make fuzz`) and the regression test that replays every input the
// fuzzers ever found (tests/fuzz_regressions_test.cpp). Bad input must end in an
// InputError (or, for the command line, a usage error); anything else (a crash, a hang,
// another exception, a sanitizer report) is a finding.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace haze::fuzz {

// A scene file: the input is written as scene.xml into a directory that also holds
// inc.xml (an includable fragment), mesh.obj, mesh.ply and grid.vol, and loaded with
// -D res=4 -D spp=1.
void sceneFile(const uint8_t* data, size_t size);
// A .vol file, read as a gridvolume would.
void volFile(const uint8_t* data, size_t size);
// A mesh: the first byte picks OBJ (even) or PLY (odd), the rest is the file.
void meshFile(const uint8_t* data, size_t size);
// A Mitsuba .serialized mesh file, read as its mesh 0 and as its mesh 1; then the same
// bytes as the decompressed data of a version 4 mesh (behind a header, compressed with
// zlib), so that what follows the decompression is fuzzed directly too.
void serializedFile(const uint8_t* data, size_t size);
// A command line: arguments separated by newlines or NULs, parsed as `haze` parses
// them; -D and -P values go through the scene define and integrator parameter parsers.
// Nothing is run.
void commandLine(const uint8_t* data, size_t size);

// The directory the harness writes into (made on first use, per process).
std::string workDir();

}  // namespace haze::fuzz
