#include "harness.h"

#include <unistd.h>
#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "app/commands/cli.h"
#include "app/commands/commands.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/scene_loader.h"
#include "io/serialized_reader.h"
#include "io/vol_io.h"
#include "scene/properties.h"

namespace haze::fuzz {

namespace fs = std::filesystem;

namespace {

void writeFile(const fs::path& p, const void* data, size_t size) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(static_cast<const char*>(data), std::streamsize(size));
}

void writeText(const fs::path& p, const char* text) { writeFile(p, text, std::strlen(text)); }

// The files a fuzzed scene may refer to.
void prepare(const fs::path& dir) {
  fs::create_directories(dir);
  writeText(dir / "inc.xml",
            "<scene version=\"0.6.0\"><bsdf type=\"diffuse\" id=\"inc\"/></scene>\n");
  writeText(dir / "mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
  writeText(dir / "mesh.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  GridData g;
  g.nx = g.ny = g.nz = 2;
  g.box.expand(Vec3(0.0f));
  g.box.expand(Vec3(1.0f));
  g.values.assign(8, 0.5f);
  writeVol((dir / "grid.vol").string(), g);
}

}  // namespace

std::string workDir() {
  // Removed when the process exits normally (a crash leaves it, with the input).
  struct Dir {
    fs::path path = fs::temp_directory_path() / ("haze_fuzz_" + std::to_string(getpid()));
    Dir() { prepare(path); }
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path.string();
}

void sceneFile(const uint8_t* data, size_t size) {
  fs::path p = fs::path(workDir()) / "scene.xml";
  writeFile(p, data, size);
  try {
    loadScene(p.string(), {{"res", "4"}, {"spp", "1"}});
  } catch (const InputError&) {
  }
}

void volFile(const uint8_t* data, size_t size) {
  fs::path p = fs::path(workDir()) / "input.vol";
  writeFile(p, data, size);
  try {
    readVol(p.string(), {"scene.xml", 1});
  } catch (const InputError&) {
  }
}

void meshFile(const uint8_t* data, size_t size) {
  if (size == 0) return;
  const bool ply = data[0] & 1;
  fs::path p = fs::path(workDir()) / (ply ? "input.ply" : "input.obj");
  writeFile(p, data + 1, size - 1);
  try {
    if (ply)
      loadPly(p.string(), {"scene.xml", 1});
    else
      loadObj(p.string(), {"scene.xml", 1});
  } catch (const InputError&) {
  }
}

void serializedFile(const uint8_t* data, size_t size) {
  fs::path p = fs::path(workDir()) / "input.serialized";
  writeFile(p, data, size);
  for (int index : {0, 1}) {
    try {
      loadSerialized(p.string(), index, {"scene.xml", 1});
    } catch (const InputError&) {
    }
  }
  uLongf packed = compressBound(uLong(size));
  std::vector<unsigned char> file(4 + packed);
  const unsigned char header[4] = {0x1C, 0x04, 0x04, 0x00};  // 0x041C, version 4
  std::memcpy(file.data(), header, 4);
  if (compress2(file.data() + 4, &packed, data, uLong(size), 1) != Z_OK) return;
  writeFile(p, file.data(), 4 + packed);
  try {
    loadSerialized(p.string(), 0, {"scene.xml", 1});
  } catch (const InputError&) {
  }
}

void commandLine(const uint8_t* data, size_t size) {
  std::vector<std::string> args{"haze"};
  std::string cur;
  for (size_t i = 0; i < size; ++i) {
    char c = char(data[i]);
    if (c == '\n' || c == '\0') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) args.push_back(cur);
  if (args.size() > 64) args.resize(64);
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  CommandLine cli;
  cli.parse(int(argv.size()), argv.data());
  for (size_t i = 1; i < args.size(); ++i) {
    try {
      std::map<std::string, std::string> defines;
      addDefine(defines, args[i]);
    } catch (const InputError&) {
    }
    try {
      Properties p("integrator", "photonmapper", {});
      applyIntegratorParams(p, {args[i]});
    } catch (const InputError&) {
    }
  }
}

}  // namespace haze::fuzz
