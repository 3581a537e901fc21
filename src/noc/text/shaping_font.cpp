#include "noc/text/shaping_font.hpp"

#include "noc/font/font_file.hpp"
#include "noc/font/harfbuzz_font.hpp"

namespace noc {

struct ShapingFont::Impl {
    std::vector<std::uint8_t> bytes; // HarfBuzz (or FreeType) reads them in place
    std::string label;
    int face_index = 0;
    std::unique_ptr<HarfBuzzFont> font;
};

ShapingFont::ShapingFont(std::vector<std::uint8_t> bytes, std::string label, int face_index)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.bytes = std::move(bytes);
    m.label = std::move(label);
    m.face_index = face_index;
    m.font = std::make_unique<HarfBuzzFont>(m.bytes, m.label, face_index);
}

ShapingFont ShapingFont::from_file(const std::string& path, int face_index) {
    return ShapingFont(read_font_file(path), path, face_index);
}

ShapingFont::~ShapingFont() = default;
ShapingFont::ShapingFont(ShapingFont&&) noexcept = default;
ShapingFont& ShapingFont::operator=(ShapingFont&&) noexcept = default;

const std::string& ShapingFont::label() const {
    return impl_->label;
}
int ShapingFont::face_index() const {
    return impl_->face_index;
}
unsigned ShapingFont::units_per_em() const {
    return impl_->font->units_per_em();
}
hb_font_t* ShapingFont::hb() const {
    return impl_->font->get();
}

} // namespace noc
