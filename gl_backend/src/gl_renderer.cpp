// placeholder: being written (issue #3)
#include "vellum/gl_backend/gl_renderer.h"
namespace vellum {
struct GlRenderer::Impl {};
GlRenderer::GlRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GlRenderer::~GlRenderer() = default;
Result<std::unique_ptr<GlRenderer>> GlRenderer::create(GlContextKind) {
    return make_error(ErrorCode::kUnsupported, "the GL backend is not built yet");
}
Result<Pixmap> GlRenderer::render(const Scene&, const RenderOptions&) {
    return make_error(ErrorCode::kUnsupported, "the GL backend is not built yet");
}
std::string GlRenderer::description() const { return {}; }
}  // namespace vellum
