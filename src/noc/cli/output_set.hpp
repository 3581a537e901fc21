#pragma once
// The files a command reads and writes, checked as one set before any work: every output is
// distinct from every input (packs, fonts, style files and the images they name, charset files,
// edit targets) and from every other output. The error names both options and the path.
#include <string>
#include <vector>

namespace noc::cli {

// A file named on the command line (or by a file named there): `option` says where it came
// from in messages ("-o", "--json", "the style file s.json's image").
struct NamedFile {
    std::string option;
    std::string path;
};

// Whether two paths name the same file: the same file when both exist (hard links, symlinks),
// else the same absolute path once the folders are resolved.
bool same_file(const std::string& a, const std::string& b);

// Throws ErrorKind::Io (as PendingOutput does for an output that is an input) naming both when an
// output is the same file as an input or as another output. Empty paths are skipped.
void check_output_set(const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& inputs);

} // namespace noc::cli
