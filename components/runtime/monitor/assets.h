// The dashboard's files (index.html, app.js, app.css), bundled by esbuild at build time and
// embedded in the binary: the page needs nothing but the monitor itself, offline.
#pragma once

#include <cstddef>

namespace tether::monitor {

struct Asset {
  const char* path;  // e.g. "/app.js"
  const char* type;  // MIME type
  const unsigned char* data;
  std::size_t size;
};

extern const Asset kAssets[];
extern const std::size_t kAssetCount;

}  // namespace tether::monitor
