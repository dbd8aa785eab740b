#include "engine/raster/svg_to_png.h"

#include <cairo.h>
#include <dlfcn.h>
#include <librsvg/rsvg.h>

#include <cmath>
#include <memory>

#include "engine/core/error.h"

namespace dyret {

namespace {

/// librsvg and cairo, loaded when the first PNG is drawn: linked, they would add some forty
/// libraries (X11 and pango among them) to every start of every command.
struct RsvgLibrary {
  decltype(&rsvg_handle_new_from_data) new_from_data{};
  decltype(&rsvg_handle_get_intrinsic_size_in_pixels) intrinsic_size{};
  decltype(&rsvg_handle_render_document) render_document{};
  decltype(&g_object_unref) object_unref{};
  decltype(&g_error_free) error_free{};
  decltype(&cairo_image_surface_create) image_surface_create{};
  decltype(&cairo_create) create{};
  decltype(&cairo_set_source_rgb) set_source_rgb{};
  decltype(&cairo_paint) paint{};
  decltype(&cairo_surface_flush) surface_flush{};
  decltype(&cairo_surface_write_to_png) write_to_png{};
  decltype(&cairo_destroy) destroy{};
  decltype(&cairo_surface_destroy) surface_destroy{};
  std::string missing;  ///< why it could not be loaded ("" when loaded)
};

template <typename Function>
bool resolve(void* library, const char* name, Function& function, std::string& missing) {
  function = reinterpret_cast<Function>(dlsym(library, name));
  if (function == nullptr && missing.empty()) {
    missing = std::string("no ") + name;
  }
  return function != nullptr;
}

const RsvgLibrary& rsvgLibrary() {
  static const RsvgLibrary library = [] {
    RsvgLibrary l;
    void* rsvg = dlopen("librsvg-2.so.2", RTLD_NOW | RTLD_LOCAL);
    void* cairo = dlopen("libcairo.so.2", RTLD_NOW | RTLD_LOCAL);
    if (rsvg == nullptr || cairo == nullptr) {
      l.missing = "librsvg and cairo are not installed (librsvg2-2)";
      return l;
    }
    std::string& m = l.missing;
    resolve(rsvg, "rsvg_handle_new_from_data", l.new_from_data, m);
    resolve(rsvg, "rsvg_handle_get_intrinsic_size_in_pixels", l.intrinsic_size, m);
    resolve(rsvg, "rsvg_handle_render_document", l.render_document, m);
    resolve(rsvg, "g_object_unref", l.object_unref, m);  // glib, a dependency of librsvg
    resolve(rsvg, "g_error_free", l.error_free, m);
    resolve(cairo, "cairo_image_surface_create", l.image_surface_create, m);
    resolve(cairo, "cairo_create", l.create, m);
    resolve(cairo, "cairo_set_source_rgb", l.set_source_rgb, m);
    resolve(cairo, "cairo_paint", l.paint, m);
    resolve(cairo, "cairo_surface_flush", l.surface_flush, m);
    resolve(cairo, "cairo_surface_write_to_png", l.write_to_png, m);
    resolve(cairo, "cairo_destroy", l.destroy, m);
    resolve(cairo, "cairo_surface_destroy", l.surface_destroy, m);
    return l;
  }();
  return library;
}

/// The message of a GError, freed.
std::string take(const RsvgLibrary& l, GError* error, const char* otherwise) {
  if (error == nullptr) {
    return otherwise;
  }
  const std::string message = error->message;
  l.error_free(error);
  return message;
}

}  // namespace

void writeSvgAsPng(const std::string& svg, const std::filesystem::path& png, double scale) {
  const RsvgLibrary& l = rsvgLibrary();
  if (!l.missing.empty()) {
    throw ConfigError(png.string() + ": cannot draw a PNG (" + l.missing + "); use FILE.svg");
  }
  GError* error = nullptr;
  const auto unref = [&l](RsvgHandle* h) { l.object_unref(h); };
  std::unique_ptr<RsvgHandle, decltype(unref)> handle(
      l.new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error), unref);
  if (!handle) {
    throw ConfigError(png.string() + ": cannot draw the plot (" +
                      take(l, error, "unreadable SVG") + ")");
  }
  gdouble width = 0.0;
  gdouble height = 0.0;
  if (!l.intrinsic_size(handle.get(), &width, &height) || width <= 0 || height <= 0) {
    throw ConfigError(png.string() + ": cannot draw the plot (the SVG has no size)");
  }
  const int w = static_cast<int>(std::ceil(width * scale));
  const int h = static_cast<int>(std::ceil(height * scale));
  const auto destroy_surface = [&l](cairo_surface_t* s) { l.surface_destroy(s); };
  const auto destroy_context = [&l](cairo_t* c) { l.destroy(c); };
  std::unique_ptr<cairo_surface_t, decltype(destroy_surface)> surface(
      l.image_surface_create(CAIRO_FORMAT_ARGB32, w, h), destroy_surface);
  std::unique_ptr<cairo_t, decltype(destroy_context)> context(l.create(surface.get()),
                                                              destroy_context);
  l.set_source_rgb(context.get(), 1.0, 1.0, 1.0);
  l.paint(context.get());
  const RsvgRectangle viewport{0.0, 0.0, static_cast<double>(w), static_cast<double>(h)};
  if (!l.render_document(handle.get(), context.get(), &viewport, &error)) {
    throw ConfigError(png.string() + ": cannot draw the plot (" +
                      take(l, error, "rendering failed") + ")");
  }
  l.surface_flush(surface.get());
  if (l.write_to_png(surface.get(), png.c_str()) != CAIRO_STATUS_SUCCESS) {
    throw ConfigError(png.string() + ": cannot be written");
  }
}

}  // namespace dyret
