#pragma once
// The launches the training bit-identity tests compare with the tile shape: the tile shape split
// into launches of 8 positions, then the work-group shape at each work-group size x round size,
// as one launch and as launches of 24 positions.
#include "noc/model/train_launch.hpp"

#include <initializer_list>
#include <vector>

namespace noc::test {

inline std::vector<TrainLaunchChoice> launch_choices(std::initializer_list<std::size_t> locals,
                                                     std::initializer_list<std::uint32_t> rounds) {
    std::vector<TrainLaunchChoice> choices;
    TrainLaunchChoice split_tile;
    split_tile.shape = TrainShape::Tile;
    split_tile.positions = 8;
    choices.push_back(split_tile);
    for (std::size_t local : locals)
        for (std::uint32_t round : rounds)
            for (std::uint32_t positions : {0u, 24u}) {
                TrainLaunchChoice w;
                w.shape = TrainShape::WorkGroup;
                w.local = local;
                w.round = round;
                w.positions = positions;
                choices.push_back(w);
            }
    return choices;
}

} // namespace noc::test
