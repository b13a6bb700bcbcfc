// OBJ through tinyobjloader (double precision build). Faces keep their
// polygons (no triangulation by the loader); vertex indices are checked here.
#include <cmath>
#include <map>

#include <tiny_obj_loader.h>

#include "io/mesh_file.h"

namespace vfs {

std::vector<MeshGroup> read_obj(const std::string& path) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    std::string why = reader.Error();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    throw MeshError("cannot read OBJ '" + path + "'" + (why.empty() ? "" : ": " + why));
  }
  const auto& xyz = reader.GetAttrib().vertices;
  const size_t nv = xyz.size() / 3;
  std::vector<MeshGroup> groups;
  std::map<std::string, size_t> by_name;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& mesh = shape.mesh;
    if (mesh.num_face_vertices.empty()) continue;  // lines or points only
    auto [it, fresh] = by_name.try_emplace(shape.name, groups.size());
    if (fresh) groups.push_back({shape.name, {}});
    MeshGroup& g = groups[it->second];
    // Faces before any `g`/`o` line belong to no named group.
    const std::string where = shape.name.empty() ? "(no group)" : "of group '" + shape.name + "'";
    size_t k = 0;
    for (size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
      const size_t count = mesh.num_face_vertices[f];
      if (k + count > mesh.indices.size())
        throw MeshError("'" + path + "': face " + std::to_string(f + 1) + " " + where +
                        " runs past the index list");
      std::vector<Vec3> facet;
      for (size_t c = 0; c < count; ++c, ++k) {
        const int vi = mesh.indices[k].vertex_index;
        if (vi < 0 || size_t(vi) >= nv)
          throw MeshError("'" + path + "': face " + std::to_string(f + 1) + " " + where +
                          " uses vertex " + std::to_string(vi + 1) + ", the file has " +
                          std::to_string(nv));
        const Vec3 p(xyz[3 * vi], xyz[3 * vi + 1], xyz[3 * vi + 2]);
        if (!p.allFinite())
          throw MeshError("'" + path + "': vertex " + std::to_string(vi + 1) + " is NaN or infinite");
        facet.push_back(p);
      }
      g.facets.push_back(std::move(facet));
    }
  }
  if (groups.empty()) throw MeshError("'" + path + "': no faces");
  return groups;
}

std::vector<MeshGroup> read_mesh_file(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".stl") return read_stl(path);
  if (ext == ".obj") return read_obj(path);
  throw MeshError("'" + path + "': unknown mesh format (expected a .stl or .obj file)");
}

}  // namespace vfs
