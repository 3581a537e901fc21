#pragma once
// Finished models on disk instead of in memory (docs/design.md, "Bounded-memory bakes"): a bake
// appends each group's models as the group completes, and the pack writer reads them back, one
// cache-buffer-layout component run at a time, when it writes a checkpoint or the pack. So a
// bake's memory does not grow with the glyphs it has finished. The file is scratch with no name
// (runtime/temporary_file's open_scratch_file_beside): nothing can open, redirect or share it,
// and it is gone when the spill is destroyed or the process ends, by SIGKILL too.
#include "noc/export/noc_pack_export.h"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/model_config.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

class NOC_PACK_EXPORT ModelSpill {
  public:
    // Creates the scratch file in the folder of `output` (the pack the models are for, whose
    // disk they will end up on); throws ErrorKind::Io naming the output when it cannot.
    ModelSpill(const std::string& output, const ModelConfig& config);
    ~ModelSpill();
    ModelSpill(const ModelSpill&) = delete;
    ModelSpill& operator=(const ModelSpill&) = delete;

    // Appends the models of `params`, laid out by `layout` (of this spill's configuration), after
    // the ones appended so far.
    void append(const CacheBufferLayout& layout, const std::vector<float>& params);
    std::uint32_t models() const { return models_; }
    // What errors name: "<output>'s finished models".
    const std::string& label() const { return label_; }
    // Component `component`'s blocks of models [first, first + count) into dst (the component's
    // stride floats a model, back to back): what the pack writer reads (nocpack.hpp ParamReader).
    void read(std::size_t component, std::uint32_t first, std::uint32_t count, float* dst) const;

  private:
    struct Group {
        std::uint32_t first = 0, count = 0;
        std::uint64_t offset = 0; // bytes; each component's run of the group, back to back
    };
    std::string label_;
    int fd_ = -1;
    std::vector<std::uint32_t> strides_;
    std::vector<std::uint64_t> before_; // floats a model of the earlier components holds
    std::vector<Group> groups_;
    std::uint32_t models_ = 0;
    std::uint64_t end_ = 0;
};

} // namespace noc
