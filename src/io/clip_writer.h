// Clips: a sequence of RGBA frames written as an animated GIF, an H.264 MP4 or a folder of PNGs.
//
// FFmpeg's libraries do the encoding (Debian's libavcodec, libavformat and libavfilter): MP4 through
// libx264 (yuv420p, so it plays in browsers and slides), GIF through libavfilter's palettegen and
// paletteuse (one palette for the whole clip, from every frame, with error diffusion), which is how
// the ffmpeg tool makes good GIFs. A GIF's frame delays are in hundredths of a second, so its frames
// are timed at round(k * 100 / fps): the clip's length stays right at any frame rate.
//
// A file is written beside its destination and renamed into place by close(): a clip that fails or
// is abandoned leaves nothing behind. A PNG folder's frames are frame_0001.png, frame_0002.png, ...
#pragma once
#include <memory>
#include <string>

namespace paperfold::io {

enum class ClipFormat { Gif, Mp4, PngFolder };

// What a path asks for: ".gif", ".mp4", or a folder (a path that ends in '/' or has no extension).
// False, with a message, for any other extension.
bool clip_format_of(const std::string& path, ClipFormat& format, std::string& error);
const char* to_string(ClipFormat f);

class ClipWriter {
 public:
  ClipWriter();
  ~ClipWriter();  // a clip that was not closed is removed
  ClipWriter(const ClipWriter&) = delete;
  ClipWriter& operator=(const ClipWriter&) = delete;
  ClipWriter(ClipWriter&&) noexcept;
  ClipWriter& operator=(ClipWriter&&) noexcept;

  // Every frame is width x height (MP4: both even). Returns a message on failure, else "".
  std::string open(const std::string& path, ClipFormat format, int width, int height, double fps);
  // RGBA bytes, top row first, width * height * 4 of them.
  std::string add_frame(const unsigned char* rgba);
  // Encodes what is buffered and puts the file in place.
  std::string close();
  int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace paperfold::io
