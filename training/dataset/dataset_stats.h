#pragma once
// `mjrescue dataset stats DIR`: counts per class and per world, text histograms of box
// size, distance, face yaw and visible fraction, and a contact sheet of random images with
// their boxes drawn (tight box solid, training box thin), read from DIR/coco.json.

#include <filesystem>
#include <string>

namespace mjr::training {

/// The report printed by `dataset stats`. Throws std::runtime_error naming the file.
std::string FormatDatasetStats(const std::filesystem::path& dir);

/// Draws a grid of `count` images of the dataset (chosen with a fixed seed, images with
/// samples first), each at half size with its boxes and class names, and writes it to
/// `png`. Returns the number of images drawn.
int WriteContactSheet(const std::filesystem::path& dir, const std::filesystem::path& png,
                      int count = 16, uint64_t seed = 1);

}  // namespace mjr::training
