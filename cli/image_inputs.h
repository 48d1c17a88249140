#pragma once
// The inputs of `lineseg segment PATH...` and the names of their outputs.
//   PATH            an image file (any name: it is read, and fails by name if it is not one)
//   FOLDER          every image file below it (recursive; extensions of IsImageFileName,
//                   case-insensitive), in sorted path order; a frame folder of the
//                   renderer (image.png beside gt.json) gives its image.png only; a folder
//                   without image files is one failed input of the batch
//   @LIST           a text file of paths, one a line (files, folders or further @lists);
//                   relative paths are relative to LIST's folder; blank lines and lines
//                   starting with '#' are skipped
// A file found twice (given and inside a given folder) is segmented once. Files under
// `skip_dir` (the output folder) are never inputs.
//
// Output names: the input's path relative to the common root of the inputs (the deepest
// folder holding every given folder and the folder of every given file), extension
// dropped: photo.jpg -> "photo", frames/a/image.png, frames/b/image.png -> "a/image",
// "b/image". Inputs that would still share a name (photo.jpg beside photo.png) keep their
// extension: "photo.jpg", "photo.png". So no two outputs collide.

#include <filesystem>
#include <string>
#include <vector>

namespace lineseg::cli {

struct ImageInput {
  std::filesystem::path path;     // to read, as given or found
  std::filesystem::path output;   // relative output name without extension (see above)
  // Non-empty for a given folder without image files: this input fails with the message
  // (like an unreadable file, it is one of the batch's failures; the others go on).
  std::string error;
};

// True for .jpg .jpeg .png .tif .tiff .ppm .pgm .pnm .bmp .exr (any case).
bool IsImageFileName(const std::filesystem::path& path);

// Throws Error naming the argument for a missing or unreadable list file or lists nested
// more than 8 deep (before any image is read).
std::vector<ImageInput> ExpandImageInputs(const std::vector<std::string>& arguments,
                                          const std::filesystem::path& skip_dir = {});

}  // namespace lineseg::cli
