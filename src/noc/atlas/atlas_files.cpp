#include "noc/atlas/atlas_files.hpp"

#include "noc/image/image_io.hpp"
#include <filesystem>

namespace noc {

namespace {

void write_page(PendingOutput& out, const std::vector<float>& pixels, const AtlasPage& page,
                int channels, AtlasFormat format) {
    if (format == AtlasFormat::Exr)
        out.commit_with([&](const std::string& tmp) {
            write_exr(tmp, pixels.data(), page.width, page.height, channels);
        });
    else
        write_png(out, pixels.data(), page.width, page.height, channels,
                  format == AtlasFormat::Png8 ? PngDepth::Bits8 : PngDepth::Bits16);
}

} // namespace

std::string atlas_page_path(const std::string& image, std::size_t page) {
    if (page == 0) return image;
    std::filesystem::path p(image);
    return (p.parent_path() /
            (p.stem().string() + "-" + std::to_string(page) + p.extension().string()))
        .string();
}

AtlasOutputs::AtlasOutputs(AtlasFileNames names, const std::vector<std::string>& inputs)
    : names_(std::move(names)), inputs_(inputs) {
    for (const std::string* path : {&names_.json, &names_.fnt, &names_.bmfont_json})
        meta_.push_back(path->empty() ? nullptr : std::make_unique<PendingOutput>(*path, inputs_));
    pages_.push_back(std::make_unique<PendingOutput>(names_.image, inputs_));
}

AtlasOutputs::~AtlasOutputs() = default;

void AtlasOutputs::write(const Atlas& atlas) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < atlas.layout.pages.size(); ++i) {
        if (i >= pages_.size())
            pages_.push_back(
                std::make_unique<PendingOutput>(atlas_page_path(names_.image, i), inputs_));
        names.push_back(
            std::filesystem::path(atlas_page_path(names_.image, i)).filename().string());
    }
    for (std::size_t i = 0; i < atlas.layout.pages.size(); ++i)
        write_page(*pages_[i], atlas.images.pages[i], atlas.layout.pages[i], atlas.images.channels,
                   names_.format);
    for (std::size_t m = 0; m < meta_.size(); ++m) {
        if (!meta_[m]) continue;
        const std::string text = m == 0   ? msdf_atlas_json(atlas, names_.y_origin, names)
                                 : m == 1 ? bmfont_text(atlas, names)
                                          : bmfont_json(atlas, names);
        meta_[m]->commit(text.data(), text.size());
    }
}

} // namespace noc
