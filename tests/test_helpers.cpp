#include "test_helpers.hpp"

namespace noc::test {

Runtime& runtime() {
    static Runtime rt; // default device selection, as users get
    return rt;
}

std::string font_path(const std::string& file) {
    return std::string(NOC_FONT_DIR) + "/" + file;
}

const std::vector<std::string>& dataset_fonts() {
    static const std::vector<std::string> fonts = {
        "Arimo-Regular.ttf", "EBGaramond-Regular.ttf", "CarterOne-Regular.ttf",
        "DancingScript-Regular.ttf", "Creepster-Regular.ttf"};
    return fonts;
}

std::vector<char32_t> dataset_chars() {
    std::vector<char32_t> c;
    for (char32_t x = 'A'; x <= 'Z'; ++x)
        c.push_back(x);
    for (char32_t x = 'a'; x <= 'z'; ++x)
        c.push_back(x);
    for (char32_t x = '0'; x <= '9'; ++x)
        c.push_back(x);
    return c;
}

} // namespace noc::test
