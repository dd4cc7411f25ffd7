// PLY and OBJ files: the YCB meshes, round trips, and clear errors for broken, empty, huge or non-manifold files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gpipm_sim/mesh_io.hpp"
#include "gpipm_sim/parametric_models.hpp"
#include "gpipm_sim/ycb_catalog.hpp"
#include "test_data.hpp"

using namespace gpipm::sim;

namespace {

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = test::temp_path(name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The message of the MeshError `read` throws (empty when none).
template <typename F>
std::string error_of(F read) {
  try {
    read();
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(MeshIo, ReadsYcbBinaryPly) {
  if (!test::have_ycb()) GTEST_SKIP() << "no YCB data in " << test::ycb_dir() << " (set GPIPM_DATA)";
  const TriangleMesh mug = read_mesh(test::ycb_dir() + "/025_mug.ply");
  EXPECT_EQ(mug.vertices.size(), 8188u);
  EXPECT_EQ(mug.faces.size(), 16384u);
  const Bounds b = bounds(mug);
  EXPECT_GT(b.size().maxCoeff(), 0.08);  // metres: a mug is about 10 cm
  EXPECT_LT(b.size().maxCoeff(), 0.2);
  EXPECT_GT(volume(mug), 0.0);
}

TEST(MeshIo, YcbCatalogueAndEveryMesh) {
  if (!test::have_ycb()) GTEST_SKIP() << "no YCB data in " << test::ycb_dir() << " (set GPIPM_DATA)";
  const auto objects = read_ycb_catalog(test::ycb_dir());
  EXPECT_EQ(objects.size(), 33u);
  for (const auto& o : objects) {
    EXPECT_TRUE(is_model_category(o.category)) << o.id;
    const TriangleMesh mesh = read_mesh(o.mesh_path);
    EXPECT_GT(mesh.faces.size(), 1000u) << o.id;
  }
}

TEST(MeshIo, PlyAndObjRoundTrip) {
  const TriangleMesh can = make_model(random_instance("can", 3));  // silver lid: several colours
  for (const bool binary : {true, false}) {
    const std::string path = test::temp_path(binary ? "rt_bin.ply" : "rt_ascii.ply").string();
    write_ply(can, path, binary);
    const TriangleMesh back = read_ply(path, {});
    ASSERT_EQ(back.vertices.size(), can.vertices.size());
    ASSERT_EQ(back.faces, can.faces);
    for (std::size_t i = 0; i < can.vertices.size(); ++i) ASSERT_TRUE(back.vertices[i].isApprox(can.vertices[i], 1e-6f));
    EXPECT_FALSE(back.face_colours.empty());
    std::filesystem::remove(path);
  }
  const std::string obj = test::temp_path("rt.obj").string();
  write_obj(can, obj);
  const TriangleMesh back = read_obj(obj);
  EXPECT_EQ(back.faces, can.faces);
  EXPECT_NEAR(volume(back), volume(can), 1e-9);
  std::filesystem::remove(obj);
}

TEST(MeshIo, ObjPolygonsSlashesNegativeIndicesAndColours) {
  // A unit cube of quads, some written with texture/normal references and relative indices.
  const std::string path = write_text("cube.obj",
                                      "# cube\no cube\n"
                                      "v 0 0 0 1 0 0\nv 1 0 0 1 0 0\nv 1 1 0 1 0 0\nv 0 1 0 1 0 0\n"
                                      "v 0 0 1 1 0 0\nv 1 0 1 1 0 0\nv 1 1 1 1 0 0\nv 0 1 1 1 0 0\n"
                                      "vt 0 0\nvn 0 0 1\n"
                                      "f 1 4 3 2\nf 5/1 6/1 7/1 8/1\nf 1//1 2//1 6//1 5//1\n"
                                      "f -5 -1 -2 -6\nf 1 5 8 4\nf 2 3 7 6\n");
  const TriangleMesh cube = read_obj(path, {});
  EXPECT_EQ(cube.vertices.size(), 8u);
  EXPECT_EQ(cube.faces.size(), 12u);
  EXPECT_TRUE(check_manifold(cube).closed_manifold());
  EXPECT_NEAR(std::abs(volume(cube)), 1.0, 1e-9);
  EXPECT_EQ(cube.colour, (Rgb8{255, 0, 0}));
  std::filesystem::remove(path);
}

TEST(MeshIo, AsciiPlyWithQuadsAndColours) {
  const std::string path = write_text("quad.ply",
                                      "ply\nformat ascii 1.0\ncomment a tetrahedron and a quad\n"
                                      "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                                      "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                                      "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n0 0 1 255 255 255\n"
                                      "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  const TriangleMesh t = read_ply(path);
  EXPECT_EQ(t.faces.size(), 4u);
  EXPECT_EQ(t.face_colours.size(), 4u);
  EXPECT_NEAR(volume(t), 1.0 / 6.0, 1e-7);
  std::filesystem::remove(path);
}

TEST(MeshIo, EmptyFiles) {
  const std::string empty = write_text("empty.ply", "");
  EXPECT_TRUE(contains(error_of([&] { read_mesh(empty); }), "empty file"));
  const std::string no_faces = write_text("noface.ply",
                                          "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                          "property float y\nproperty float z\nelement face 0\n"
                                          "property list uchar int vertex_indices\nend_header\n0 0 0\n");
  const std::string msg = error_of([&] { read_mesh(no_faces); });
  EXPECT_TRUE(contains(msg, "no faces")) << msg;
  EXPECT_TRUE(contains(msg, no_faces)) << msg;
  const std::string empty_obj = write_text("empty.obj", "# nothing\n");
  EXPECT_TRUE(contains(error_of([&] { read_mesh(empty_obj); }), "no vertices"));
  for (const auto& p : {empty, no_faces, empty_obj}) std::filesystem::remove(p);
}

TEST(MeshIo, BrokenFilesNameFileAndPlace) {
  // A bad number in ASCII PLY: the line is named.
  const std::string bad_number = write_text("badnum.ply",
                                            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                            "property float y\nproperty float z\nelement face 1\n"
                                            "property list uchar int vertex_indices\nend_header\n"
                                            "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n");
  std::string msg = error_of([&] { read_mesh(bad_number); });
  EXPECT_TRUE(contains(msg, bad_number + ":11:")) << msg;
  EXPECT_TRUE(contains(msg, "'zero'")) << msg;
  // A face pointing past the vertices.
  const std::string bad_index = write_text("badidx.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  msg = error_of([&] { read_mesh(bad_index); });
  EXPECT_TRUE(contains(msg, bad_index + ":4:")) << msg;
  EXPECT_TRUE(contains(msg, "vertex 7")) << msg;
  // Not a PLY at all, and a header without end.
  const std::string not_ply = write_text("notply.ply", "solid cube\nfacet normal 0 0 1\n");
  EXPECT_TRUE(contains(error_of([&] { read_mesh(not_ply); }), "not a PLY file"));
  const std::string no_end = write_text("noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_TRUE(contains(error_of([&] { read_mesh(no_end); }), "end_header"));
  const std::string unknown = write_text("mesh.stl", "x");
  EXPECT_TRUE(contains(error_of([&] { read_mesh(unknown); }), "unknown mesh format"));
  EXPECT_TRUE(contains(error_of([] { read_mesh("/nonexistent/dir/mesh.ply"); }), "cannot open"));
  for (const auto& p : {bad_number, bad_index, not_ply, no_end, unknown}) std::filesystem::remove(p);
}

TEST(MeshIo, TruncatedBinaryPly) {
  const TriangleMesh box = make_model("box");
  const std::string path = test::temp_path("trunc.ply").string();
  write_ply(box, path, true);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 20);
  const std::string msg = error_of([&] { read_ply(path); });
  EXPECT_TRUE(contains(msg, "byte")) << msg;
  EXPECT_TRUE(contains(msg, "face")) << msg;
  std::filesystem::remove(path);
  if (test::have_ycb()) {
    // The real file cut in the middle of its vertices: refused before reading the faces.
    const std::string cut = test::temp_path("cut_mug.ply").string();
    std::filesystem::copy_file(test::ycb_dir() + "/025_mug.ply", cut);
    std::filesystem::resize_file(cut, 100000);
    const std::string m = error_of([&] { read_ply(cut); });
    EXPECT_TRUE(contains(m, "truncated")) << m;
    std::filesystem::remove(cut);
  }
}

TEST(MeshIo, HugeFilesAreRefusedBeforeAllocating) {
  const std::string huge = write_text("huge.ply",
                                      "ply\nformat binary_little_endian 1.0\nelement vertex 3000000000\n"
                                      "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                                      "property list uchar int vertex_indices\nend_header\n");
  std::string msg = error_of([&] { read_ply(huge); });
  EXPECT_TRUE(contains(msg, huge + ":3:")) << msg;
  EXPECT_TRUE(contains(msg, "max_vertices")) << msg;
  // The limits are options: a small limit refuses an ordinary model.
  const std::string path = test::temp_path("limit.obj").string();
  write_obj(make_model("ball"), path);
  MeshReadOptions options;
  options.max_faces = 100;
  msg = error_of([&] { read_obj(path, options); });
  EXPECT_TRUE(contains(msg, "max_faces")) << msg;
  options = {};
  options.max_file_bytes = 1000;
  msg = error_of([&] { read_obj(path, options); });
  EXPECT_TRUE(contains(msg, "max_file_bytes")) << msg;
  std::filesystem::remove(huge);
  std::filesystem::remove(path);
}

TEST(MeshIo, NonManifoldAndOpenSurfaces) {
  // Three triangles on one edge.
  const std::string fin = write_text("fin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n");
  std::string msg = error_of([&] { read_mesh(fin); });
  EXPECT_TRUE(contains(msg, "non-manifold")) << msg;
  EXPECT_TRUE(contains(msg, "vertices 0-1")) << msg;
  MeshReadOptions allow;
  allow.allow_non_manifold = true;
  EXPECT_EQ(read_mesh(fin, allow).faces.size(), 3u);
  // One triangle is an open surface: fine by default, refused when closed surfaces are required.
  const std::string open = write_text("open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(read_mesh(open).faces.size(), 1u);
  MeshReadOptions closed;
  closed.require_closed = true;
  EXPECT_TRUE(contains(error_of([&] { read_mesh(open, closed); }), "boundary edges"));
  std::filesystem::remove(fin);
  std::filesystem::remove(open);
}
