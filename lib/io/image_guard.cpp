#include "io/image_guard.h"

#include <cctype>
#include <cstring>

#include "core/error.h"

namespace ts {

namespace {

std::uint16_t le16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::uint32_t le32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) |
         (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[3]} << 24);
}

// Deflate cannot compress more than 1032:1 (a 258-byte match in a
// 2-bit code, roughly); PNG adds a filter byte per row. A PNG whose IDAT
// chunks are smaller than raw / 1032 is truncated or corrupt.
constexpr std::size_t kDeflateMaxRatio = 1032;

ImageHeader png_header(const std::vector<std::uint8_t>& b,
                       const std::string& source) {
  ImageHeader h;
  h.container = ImageContainer::kPng;
  // Signature (8), then IHDR: length (4), "IHDR", width, height, bit depth,
  // colour type, ...
  if (b.size() < 33 || std::memcmp(&b[12], "IHDR", 4) != 0)
    throw Error(source, "PNG is corrupt: no IHDR chunk at its start");
  h.width = read_be32(&b[16]);
  h.height = read_be32(&b[20]);
  const int bits = b[24];
  const int colour = b[25];
  // Channels as OpenCV decodes them: palettes expand to BGR(A).
  switch (colour) {
    case 0: h.channels = 1; break;
    case 2: h.channels = 3; break;
    case 3: h.channels = 4; break;
    case 4: h.channels = 2; break;
    case 6: h.channels = 4; break;
    default:
      throw Error(source, "PNG has an unknown colour type " +
                              std::to_string(colour));
  }
  if (bits != 1 && bits != 2 && bits != 4 && bits != 8 && bits != 16)
    throw Error(source, "PNG has an invalid bit depth " + std::to_string(bits));
  h.bytes_per_sample = bits == 16 ? 2 : 1;
  // The IDAT bytes, walking the chunks that lie inside the buffer.
  std::size_t idat = 0;
  for (std::size_t pos = 8; pos + 12 <= b.size();) {
    const std::size_t length = read_be32(&b[pos]);
    if (length > b.size() - pos - 12) break;
    if (std::memcmp(&b[pos + 4], "IDAT", 4) == 0) idat += length;
    pos += 12 + length;
  }
  const int stored_channels =
      colour == 0 ? 1 : colour == 2 ? 3 : colour == 3 ? 1 : colour == 4 ? 2 : 4;
  const double row_bytes =
      1.0 + (static_cast<double>(h.width) * stored_channels * bits + 7) / 8;
  const double raw = row_bytes * static_cast<double>(h.height);
  if (h.width > 0 && h.height > 0 &&
      raw > static_cast<double>(kDeflateMaxRatio) * idat + 1024.0)
    throw Error(source, "PNG is truncated: its " + std::to_string(idat) +
                            " bytes of image data cannot hold the " +
                            std::to_string(h.width) + "x" +
                            std::to_string(h.height) +
                            " pixels its header announces");
  return h;
}

ImageHeader pnm_header(const std::vector<std::uint8_t>& b,
                       const std::string& source) {
  ImageHeader h;
  h.container = ImageContainer::kPnm;
  const char kind = static_cast<char>(b[1]);
  const bool bitmap = kind == '1' || kind == '4';
  const bool colour = kind == '3' || kind == '6';
  const bool ascii = kind >= '1' && kind <= '3';
  std::size_t pos = 2;
  std::string w, hh, maxval = "1";
  if (!pnm_token(b, pos, w) || !pnm_token(b, pos, hh) ||
      (!bitmap && !pnm_token(b, pos, maxval)))
    throw Error(source, "PNM header is corrupt (expected 'P" +
                            std::string(1, kind) + " <width> <height>" +
                            (bitmap ? "" : " <maxval>") + "')");
  if (w.size() > 9 || hh.size() > 9 || maxval.size() > 9)
    throw Error(source, "PNM header has an implausible size or maxval");
  h.width = std::stol(w);
  h.height = std::stol(hh);
  const long max = std::stol(maxval);
  if (max < 1 || max > 65535)
    throw Error(source, "PNM maxval is " + maxval + " (expected 1 to 65535)");
  // OpenCV decodes bitmaps and gray maps as one channel, pixmaps as three.
  h.channels = colour ? 3 : 1;
  h.bytes_per_sample = max > 255 ? 2 : 1;
  if (h.width <= 0 || h.height <= 0) return h;  // reported by the caller
  const std::size_t samples = static_cast<std::size_t>(h.width) *
                              static_cast<std::size_t>(h.height) *
                              static_cast<std::size_t>(h.channels);
  const std::size_t data = pos < b.size() ? b.size() - pos - 1 : 0;
  // Binary: every sample stored; bitmaps 8 pixels per byte per row. Plain
  // text: at least a digit and a separator per sample (bitmaps: a digit).
  std::size_t needed;
  if (ascii)
    needed = bitmap ? samples : 2 * samples - 1;
  else if (bitmap)
    needed = static_cast<std::size_t>(h.height) *
             ((static_cast<std::size_t>(h.width) + 7) / 8);
  else
    needed = samples * static_cast<std::size_t>(h.bytes_per_sample);
  if (pos >= b.size() || data < needed)
    throw Error(source, "PNM data is truncated: the header says " + w + "x" +
                            hh + ", which needs at least " +
                            std::to_string(needed) + " bytes, found " +
                            std::to_string(data));
  return h;
}

ImageHeader bmp_header(const std::vector<std::uint8_t>& b,
                       const std::string& source) {
  ImageHeader h;
  h.container = ImageContainer::kBmp;
  // File header (14 bytes), then the info header: 12 bytes (OS/2) or at
  // least 40 (Windows), whose fields below must lie inside the buffer.
  if (b.size() < 18) throw Error(source, "BMP header is truncated");
  const std::uint32_t info = le32(&b[14]);
  if (b.size() < (info < 40 ? 26u : 54u))
    throw Error(source, "BMP header is truncated");
  if (info < 40) {  // the old 12-byte OS/2 header: 16-bit sizes
    h.width = le16(&b[18]);
    h.height = le16(&b[20]);
  } else {
    h.width = static_cast<std::int32_t>(le32(&b[18]));
    const std::int32_t height = static_cast<std::int32_t>(le32(&b[22]));
    h.height = height < 0 ? -static_cast<long>(height) : height;
  }
  // OpenCV decodes BMPs to three or four 8-bit channels.
  h.channels = 4;
  const int bpp = info < 40 ? le16(&b[24]) : le16(&b[28]);
  const std::uint32_t compression = info < 40 ? 0 : le32(&b[30]);
  if (h.width <= 0 || h.height <= 0) return h;
  if (compression == 0 && bpp > 0) {  // uncompressed: rows padded to 4 bytes
    const std::size_t row =
        ((static_cast<std::size_t>(h.width) * bpp + 31) / 32) * 4;
    const std::size_t needed = row * static_cast<std::size_t>(h.height);
    const std::uint32_t offset = le32(&b[10]);
    const std::size_t data = offset < b.size() ? b.size() - offset : 0;
    if (data < needed)
      throw Error(source, "BMP data is truncated: " +
                              std::to_string(h.width) + "x" +
                              std::to_string(h.height) + " pixels need " +
                              std::to_string(needed) + " bytes, found " +
                              std::to_string(data));
  }
  return h;
}

ImageHeader tiff_header(const std::vector<std::uint8_t>& b,
                        const std::string& source) {
  ImageHeader h;
  h.container = ImageContainer::kTiff;
  const bool little = b[0] == 'I';
  auto u16 = [&](std::size_t p) -> std::uint32_t {
    return little ? le16(&b[p]) : static_cast<std::uint32_t>(b[p] << 8 | b[p + 1]);
  };
  auto u32 = [&](std::size_t p) -> std::uint32_t {
    return little ? le32(&b[p]) : read_be32(&b[p]);
  };
  if (b.size() < 8) throw Error(source, "TIFF header is truncated");
  const std::size_t ifd = u32(4);
  if (ifd > b.size() || b.size() - ifd < 2)
    throw Error(source, "TIFF is corrupt: its first directory lies outside "
                        "the file");
  const std::size_t entries = u16(ifd);
  if ((b.size() - ifd - 2) / 12 < entries)
    throw Error(source, "TIFF is truncated inside its first directory");
  long bits = 1, samples = 1;
  for (std::size_t k = 0; k < entries; ++k) {
    const std::size_t e = ifd + 2 + 12 * k;
    const std::uint32_t tag = u16(e), type = u16(e + 2);
    // SHORT values sit in the first two bytes of the value field.
    const std::uint32_t value = type == 3 ? u16(e + 8) : u32(e + 8);
    if (tag == 256) h.width = value;
    if (tag == 257) h.height = value;
    if (tag == 258 && u32(e + 4) == 1) bits = value;
    if (tag == 277) samples = value;
  }
  if (samples < 1 || samples > 16)
    throw Error(source, "TIFF has " + std::to_string(samples) +
                            " samples per pixel (expected 1 to 16)");
  if (bits < 1 || bits > 64)
    throw Error(source, "TIFF has " + std::to_string(bits) +
                            " bits per sample (expected 1 to 64)");
  h.channels = static_cast<int>(samples < 4 ? 4 : samples);  // RGBA at most
  h.bytes_per_sample = bits > 16 ? 4 : bits > 8 ? 2 : 1;
  return h;
}

ImageHeader jpeg_header(const std::vector<std::uint8_t>& b,
                        const std::string& source) {
  ImageHeader h;
  h.container = ImageContainer::kJpeg;
  // Markers from byte 2: 0xFF, kind, 16-bit big-endian length. The frame
  // header (SOF0..SOF15 but DHT C4, JPG C8, DAC CC) holds the size.
  for (std::size_t pos = 2; pos + 4 <= b.size();) {
    if (b[pos] != 0xFF) break;
    const int kind = b[pos + 1];
    const std::size_t length = static_cast<std::size_t>(b[pos + 2] << 8 | b[pos + 3]);
    if (kind >= 0xC0 && kind <= 0xCF && kind != 0xC4 && kind != 0xC8 &&
        kind != 0xCC) {
      if (pos + 10 > b.size()) break;
      h.height = b[pos + 5] << 8 | b[pos + 6];
      h.width = b[pos + 7] << 8 | b[pos + 8];
      h.channels = 4;
      return h;
    }
    if (length < 2) break;
    pos += 2 + length;
  }
  throw Error(source, "JPEG is corrupt: no frame header before the data");
}

}  // namespace

std::uint32_t read_be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) |
         (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
}

bool pnm_token(const std::vector<std::uint8_t>& b, std::size_t& pos,
               std::string& token) {
  token.clear();
  while (pos < b.size()) {
    if (b[pos] == '#') {
      while (pos < b.size() && b[pos] != '\n') ++pos;
    } else if (std::isspace(b[pos])) {
      ++pos;
    } else {
      break;
    }
  }
  while (pos < b.size() && std::isdigit(b[pos])) token.push_back(b[pos++]);
  return !token.empty();
}

ImageContainer sniff_image(const std::vector<std::uint8_t>& b) {
  static const std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= 8 && std::memcmp(b.data(), kPng, 8) == 0)
    return ImageContainer::kPng;
  if (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6' &&
      std::isspace(b[2]))
    return ImageContainer::kPnm;
  if (b.size() >= 2 && b[0] == 'B' && b[1] == 'M') return ImageContainer::kBmp;
  if (b.size() >= 4 &&
      ((b[0] == 'I' && b[1] == 'I' && b[2] == 42 && b[3] == 0) ||
       (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && b[3] == 42)))
    return ImageContainer::kTiff;
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF)
    return ImageContainer::kJpeg;
  return ImageContainer::kOther;
}

ImageHeader guard_image_bytes(const std::vector<std::uint8_t>& bytes,
                              const std::string& source,
                              std::size_t max_bytes) {
  ImageHeader h;
  switch (sniff_image(bytes)) {
    case ImageContainer::kPng: h = png_header(bytes, source); break;
    case ImageContainer::kPnm: h = pnm_header(bytes, source); break;
    case ImageContainer::kBmp: h = bmp_header(bytes, source); break;
    case ImageContainer::kTiff: h = tiff_header(bytes, source); break;
    case ImageContainer::kJpeg: h = jpeg_header(bytes, source); break;
    case ImageContainer::kOther:
      throw Error(source, "not an image of a known kind (PNG, PGM/PPM/PBM, "
                          "BMP, TIFF or JPEG)");
  }
  // Each side below 2^24 first, so that the product below cannot overflow.
  if (h.width <= 0 || h.height <= 0 || h.width >= (1L << 24) ||
      h.height >= (1L << 24))
    throw Error(source, "image has an implausible size " +
                            std::to_string(h.width) + "x" +
                            std::to_string(h.height));
  if (h.decoded_bytes() > max_bytes)
    throw Error(source, "image of " + std::to_string(h.width) + "x" +
                            std::to_string(h.height) +
                            " pixels is too large to decode (over " +
                            std::to_string(max_bytes >> 20) + " MiB)");
  return h;
}

}  // namespace ts
