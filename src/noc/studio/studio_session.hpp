#pragma once
// One studio session (docs/studio.md): the pack being edited, the font it shapes with, and the
// files the command line named. Renders go through a TextRenderer on a device of their own, one
// at a time; edits run on the job worker (job_worker.hpp) with a second device, on a copy of the
// pack that replaces the session's only when the edit ends well. Nothing is written except by
// save_pack and save_style, atomically (runtime/atomic_file), to the paths the command line
// named; a studio killed at any point leaves every file as it was.
#include "noc/feedback/edit_settings.hpp"
#include "noc/image/image_io.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/studio/job_worker.hpp"
#include "noc/style/style_graph.hpp"

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace noc {
class Runtime;
class TextRenderer;
class PackTextures;
class Rasterizer;
} // namespace noc

namespace noc::studio {

struct StudioConfig {
    std::string pack_path; // the pack (read already into `pack`)
    NocPack pack;
    std::string font_path; // the font to shape with; "" for the pack's embedded font
    int face = 0;
    std::string style_path;          // --style: the graph the page starts from ("" for none); image
                                     // nodes' files are read from its folder, and only there
    std::string style_text;          // its text
    std::string pack_out;            // where "save pack" writes ("" : refused)
    std::string style_out;           // where "save style" writes ("" : refused)
    std::vector<std::string> inputs; // every file read; no save overwrites one
    std::string device;              // the OpenCL device (runtime/device.hpp's spec)
};

struct RenderRequest {
    std::string text;
    float size = 64;
    float color[4] = {1, 1, 1, 1};
    float background[4] = {0, 0, 0, 1};
    float padding = 16;
    std::string style_json; // "" : no style (the plain fill)
};

struct RenderResult {
    Rgba8Image image;
    double render_ms = 0;   // the whole call: layout, any kernel build, the frame, the read-back
    double frame_ms = 0;    // the rasterizer's device time
    int programs_built = 0; // OpenCL programs built in this render (a new shape of style graph)
    std::size_t instances = 0;
};

// `noc scene`'s generated scene (render/scene.hpp) of the pack's glyphs, drawn with the style.
struct SceneRequest {
    std::uint32_t instances = 500;
    std::uint64_t seed = 1;
    int width = 960, height = 540;
    float min_size = 8, max_size = 64;
    bool rotate = true;
    std::string style_json; // "" : no style
};

struct SceneResult {
    Rgba8Image image;
    double render_ms = 0;            // the whole call
    double frame_ms = 0, bin_ms = 0; // the rasterizer's device time, and binning's share
    int programs_built = 0;
};
constexpr std::uint32_t kMaxSceneInstances = 200000;
constexpr int kMaxSceneSide = 4096;

struct EditRequest {
    std::uint32_t glyph = 0;
    std::vector<float> target; // kEditFrame² coverage, 1 = ink, top row first
    EditMode mode = EditMode::Cache;
    int iterations = 60;
};

// The side of a glyph's edit frame (EditSettings::render_size's default), pixels.
constexpr int kEditFrame = 512;
constexpr int kMaxEditIterations = 5000;
constexpr std::size_t kMaxTextBytes = 4096;
constexpr std::size_t kMaxListedImages = 256;

class Session {
  public:
    // Opens the render device and the font; throws noc::Error.
    explicit Session(StudioConfig config);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    const StudioConfig& config() const { return config_; }
    // A copy of the pack as edited so far.
    NocPack pack() const;
    std::uint64_t pack_generation() const;

    // Parses a style as the page sends it (the --style schema), with image files only from the
    // --style file's folder; throws InvalidArgument with one line naming the place.
    StyleGraph parse_page_style(const std::string& json) const;
    RenderResult render(const RenderRequest& request);
    // The images an image node may name: the PNG and EXR files of the --style file's folder
    // (at most kMaxListedImages, sorted; none without --style).
    std::vector<std::string> style_images() const;
    // The scene `noc scene --instances N --seed S --width W --height H --min-size A --max-size B
    // [--no-rotation] --style FILE` draws, with the pack as edited so far.
    SceneResult scene(const SceneRequest& request);
    // Glyph `glyph`'s render in its edit frame (kEditFrame², as `noc eval --infer-size 512`).
    std::vector<float> glyph_frame(std::uint32_t glyph);

    // Queues an edit; its job id. Throws InvalidArgument before queueing for a bad request.
    std::uint64_t start_edit(EditRequest request);
    JobWorker& jobs() { return jobs_; }
    // Texture mode's last result: its render in the glyph's frame (empty before one). The
    // texture itself (at the pack's texture size) replaces the glyph's in the text and scene
    // renders until the next cache-mode edit; saves write the pack without it.
    std::vector<float> texture_result() const;

    // Writes the pack to the command line's -o; its path. Throws when there is none.
    std::string save_pack();
    // Writes `json` (checked first) to the command line's --style-out; its path.
    std::string save_style(const std::string& json);

  private:
    StudioConfig config_;
    std::string style_dir_; // the --style file's folder ("" : no image files)
    mutable std::mutex state_mu_;
    NocPack pack_;
    std::uint64_t generation_ = 1;
    std::vector<float> texture_result_;
    struct TextureOverride {
        std::uint32_t glyph = 0;
        std::vector<float> texels;
        std::uint64_t generation = 0; // of the pack it was edited from
        std::uint64_t version = 0;    // each texture-mode edit's
    } override_;
    std::uint64_t renderer_override_ = 0, scene_override_ = 0; // the versions applied

    std::mutex render_mu_; // the render device and everything on it
    std::unique_ptr<Runtime> render_rt_;
    std::unique_ptr<TextRenderer> renderer_;
    std::uint64_t renderer_generation_ = 0;
    NocPack scene_pack_; // what scene_textures_ were inferred from
    std::unique_ptr<PackTextures> scene_textures_;
    std::unique_ptr<Rasterizer> scene_raster_;
    std::uint64_t scene_generation_ = 0;

    std::unique_ptr<Runtime> edit_rt_; // made on the worker's thread by the first edit
    std::mutex save_mu_;
    JobWorker jobs_; // last: stopped (joined) first
};

} // namespace noc::studio
