// Generates a world from a seed, renders it and writes <out>.png (colour | depth | ids) and <out>.yaml.
//   gpipm_sim_render_png [seed] [objects] [out] [ycb_directory]
// With a YCB directory every object is a YCB scan of its category instead of a parametric model.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "gpipm_sim/frame_picture.hpp"
#include "gpipm_sim/world_generator.hpp"
#include "gpipm_sim/world_yaml.hpp"

using namespace gpipm::sim;

int main(int argc, char** argv) {
  try {
    const uint64_t seed = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 3;
    const int objects = argc > 2 ? std::atoi(argv[2]) : 8;
    const std::string out = argc > 3 ? argv[3] : "sim_world";
    WorldGeneratorOptions options;
    options.placement_half_size = {0.3, 0.22};
    CategoryMix mix;
    if (argc > 4) {
      options.ycb_share = 1.0;
      options.ycb_directory = argv[4];
      options.close_fraction = 0.4;
      mix = {{"can", 1}, {"box", 1}, {"bottle", 1}, {"mug", 1}, {"cup", 1}, {"bowl", 1}, {"fruit", 1},
             {"banana", 1}, {"ball", 1}};
    }
    const World world = generate_world(seed, objects, mix, options);
    RgbdCamera camera;
    const RgbdFrame frame = camera.render(world);
    write_frame_png(frame, out + ".png");
    save_world(world, out + ".yaml");
    std::printf("wrote %s.png and %s.yaml (%zu objects, %.1f ms)\n", out.c_str(), out.c_str(), world.objects.size(),
                frame.render_milliseconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gpipm_sim_render_png: %s\n", e.what());
    return 1;
  }
  return 0;
}
