#include "sim/world/without_keyframes.h"

#include <tinyxml2.h>

#include <array>
#include <cstring>
#include <filesystem>

#include "sim/world/mujoco_errors.h"

namespace ropras3::sim::world {

std::unique_ptr<mjModel, void (*)(mjModel*)> load_without_keyframes(const std::string& path) {
  std::unique_ptr<mjModel, void (*)(mjModel*)> none(nullptr, mj_deleteModel);
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return none;
  tinyxml2::XMLElement* root = doc.RootElement();
  bool removed = false;
  while (tinyxml2::XMLElement* key = root->FirstChildElement("keyframe")) {
    root->DeleteChild(key);
    removed = true;
  }
  if (!removed) return none;
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  const int size = printer.CStrSize() - 1;  // without the terminating NUL

  // The edited text stands in for the file under its own name (MuJoCo's virtual file system
  // is searched first), so includes and mesh folders resolve from the file's folder as before.
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB of fixed-size name tables: not on the stack
  mj_defaultVFS(vfs.get());
  const std::string name = std::filesystem::path(path).filename().string();
  std::unique_ptr<mjModel, void (*)(mjModel*)> model(nullptr, mj_deleteModel);
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), size) == 0) {
    const int id = mj_findFileVFS(vfs.get(), name.c_str());
    std::memcpy(vfs->filedata[id], printer.CStr(), std::size_t(size));
    std::array<char, 1024> err{};
    try {
      model.reset(mj_loadXML(path.c_str(), vfs.get(), err.data(), int(err.size())));
    } catch (const MujocoError&) {
    }
  }
  mj_deleteVFS(vfs.get());
  return model;
}

}  // namespace ropras3::sim::world
