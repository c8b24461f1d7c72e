// tinygltf 2.7 and stb_image compiled into the fuzz target (instead of Debian's libtinygltf) so that
// libFuzzer's coverage and the sanitizers reach inside them. Only the fuzz build uses this file.
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <tiny_gltf.h>
