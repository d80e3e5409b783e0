// Reader for Vision Research Phantom .cine files (grey, uncompressed or 10-bit packed).
//
// The format, little-endian throughout, as this reader uses it:
//   CINEFILEHEADER (44 bytes at 0): Type "CI", Headersize, Compression, Version, FirstMovieImage,
//     TotalImageCount, FirstImageNo (number of the file's first image, the trigger being image 0),
//     ImageCount, OffImageHeader, OffSetup, OffImageOffsets, TriggerTime.
//   BITMAPINFOHEADER (40 bytes at OffImageHeader): biWidth, biHeight (negative: rows stored
//     top-down, else bottom-up as in a BMP), biBitCount (8 or 16), biCompression (0 BI_RGB,
//     256 BI_PACKED = "P10", 1024 12-bit packed), biSizeImage (bytes per image), biClrImportant.
//   SETUP (at OffSetup, packed to 1 byte): FrameRate16 at 0, Mark "ST" at 140, Length (bytes of
//     this version's SETUP) at 142, FrameRate at 768, CFA at 808, RealBPP at 896. Old files have
//     a shorter SETUP, so a field is read only where Length covers it.
//   Tagged information blocks fill OffSetup + Length .. OffImageOffsets: BlockSize (u32, with its
//     8-byte head), Type (u16), Reserved (u16), data. Type 1002, the time-only block, holds one
//     TIME64 per image (u32 fractions of a second in units of 2^-32, whose 2 low bits are sync
//     flags, then u32 seconds).
//   The image-offset table at OffImageOffsets: one int64 file position per image. Images are not
//     evenly spaced in general (annotations can differ), so positions come only from the table.
//   Each image: AnnotationSize (u32, counting itself and the ImageSize that ends the annotation),
//     annotation data, ImageSize (u32), then the pixels at position + AnnotationSize.
//   Pixels: 8-bit, or 16-bit words holding RealBPP significant bits, rows bottom-up unless
//     biHeight < 0; or P10, 4 pixels in 5 bytes, most significant bit first, rows top-down
//     (PCC writes P10 top-down although biHeight is positive: hypercine's reference decode of
//     packed_12bpp.cine and pims both read it so, and the test shows the bottom-up reading
//     differs by up to 109 grey levels). P10 codes are 12-bit sensor values companded to 10 bits;
//     the table of Appendix 1 of Vision Research's specification maps them back (that file's
//     SETUP.WhiteLevel 1014 maps to 4064, the WhiteLevel of the 12-bit files).
//   Files written by dicengine/hypercine's HyperCine::write_frame have Type 0, no SETUP
//     (OffSetup 0) and no annotations: the table points straight at the pixels.
//
// Sources: Vision Research, "The CINE File Format" (SDK release 640, 2007) and the SETUP layout of
// later releases (as transcribed in nasa/upsp vr_cine.h); soft-matter/pims pims/cine.py (field
// lists, tagged blocks, 10-bit unpacking); dicengine/hypercine src/hypercine.cpp (P10 row order,
// the 10-to-12-bit table, its 8-bit conversions); the sample files' own bytes.
#include "tracking/cine_video_source.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/input_error.h"

namespace hoverlab {
namespace {

constexpr std::uint64_t kFileHeaderBytes = 44;
constexpr std::uint64_t kBitmapHeaderBytes = 40;
constexpr std::uint64_t kSetupMarkOffset = 140;   // "ST", then Length
constexpr std::uint64_t kSetupFrameRateOffset = 768;
constexpr std::uint64_t kSetupCfaOffset = 808;
constexpr std::uint64_t kSetupRealBppOffset = 896;
constexpr std::uint32_t kBiRgb = 0;
constexpr std::uint32_t kBiPacked10 = 256;
constexpr std::uint32_t kBiPacked12 = 1024;
constexpr std::uint16_t kTimeOnlyBlock = 1002;
constexpr std::uint16_t kRangeDataBlock = 1004;
constexpr std::uint32_t kAnnotationHeadBytes = 8;  // AnnotationSize and ImageSize
constexpr int kMaxSide = 65535;                    // SETUP.ImWidth and ImHeight are 16-bit

// Appendix 1 of Vision Research's CINE specification: the 12-bit value of each 10-bit P10 code.
// Near-linear at the dark end, quadratic above, flat at 4095 past code 1014 (the sensor's white).
constexpr std::array<std::uint16_t, 1024> kP10To12Bit = {
    2,    5,    6,    7,    8,    9,    10,   11,   12,   13,   14,   15,   16,   17,   17,   18,
    19,   20,   21,   22,   23,   24,   25,   26,   27,   28,   29,   30,   31,   32,   33,   33,
    34,   35,   36,   37,   38,   39,   40,   41,   42,   43,   44,   45,   46,   47,   48,   48,
    49,   50,   51,   52,   53,   54,   55,   56,   57,   58,   59,   60,   61,   62,   63,   63,
    64,   65,   66,   67,   68,   69,   70,   71,   72,   73,   74,   75,   76,   77,   78,   79,
    79,   80,   81,   82,   83,   84,   85,   86,   87,   88,   89,   90,   91,   92,   93,   94,
    94,   95,   96,   97,   98,   99,   100,  101,  102,  103,  104,  105,  106,  107,  108,  109,
    110,  110,  111,  112,  113,  114,  115,  116,  117,  118,  119,  120,  121,  122,  123,  124,
    125,  125,  126,  127,  128,  129,  130,  131,  132,  133,  134,  135,  136,  137,  137,  138,
    139,  140,  141,  142,  143,  144,  145,  146,  147,  148,  149,  150,  151,  152,  153,  154,
    156,  157,  158,  159,  160,  161,  162,  163,  164,  165,  167,  168,  169,  170,  171,  172,
    173,  175,  176,  177,  178,  179,  181,  182,  183,  184,  186,  187,  188,  189,  191,  192,
    193,  194,  196,  197,  198,  200,  201,  202,  204,  205,  206,  208,  209,  210,  212,  213,
    215,  216,  217,  219,  220,  222,  223,  225,  226,  227,  229,  230,  232,  233,  235,  236,
    238,  239,  241,  242,  244,  245,  247,  249,  250,  252,  253,  255,  257,  258,  260,  261,
    263,  265,  266,  268,  270,  271,  273,  275,  276,  278,  280,  281,  283,  285,  287,  288,
    290,  292,  294,  295,  297,  299,  301,  302,  304,  306,  308,  310,  312,  313,  315,  317,
    319,  321,  323,  325,  327,  328,  330,  332,  334,  336,  338,  340,  342,  344,  346,  348,
    350,  352,  354,  356,  358,  360,  362,  364,  366,  368,  370,  372,  374,  377,  379,  381,
    383,  385,  387,  389,  391,  394,  396,  398,  400,  402,  404,  407,  409,  411,  413,  416,
    418,  420,  422,  425,  427,  429,  431,  434,  436,  438,  441,  443,  445,  448,  450,  452,
    455,  457,  459,  462,  464,  467,  469,  472,  474,  476,  479,  481,  484,  486,  489,  491,
    494,  496,  499,  501,  504,  506,  509,  511,  514,  517,  519,  522,  524,  527,  529,  532,
    535,  537,  540,  543,  545,  548,  551,  553,  556,  559,  561,  564,  567,  570,  572,  575,
    578,  581,  583,  586,  589,  592,  594,  597,  600,  603,  606,  609,  611,  614,  617,  620,
    623,  626,  629,  632,  635,  637,  640,  643,  646,  649,  652,  655,  658,  661,  664,  667,
    670,  673,  676,  679,  682,  685,  688,  691,  694,  698,  701,  704,  707,  710,  713,  716,
    719,  722,  726,  729,  732,  735,  738,  742,  745,  748,  751,  754,  758,  761,  764,  767,
    771,  774,  777,  781,  784,  787,  790,  794,  797,  800,  804,  807,  811,  814,  817,  821,
    824,  828,  831,  834,  838,  841,  845,  848,  852,  855,  859,  862,  866,  869,  873,  876,
    880,  883,  887,  890,  894,  898,  901,  905,  908,  912,  916,  919,  923,  927,  930,  934,
    938,  941,  945,  949,  952,  956,  960,  964,  967,  971,  975,  979,  982,  986,  990,  994,
    998,  1001, 1005, 1009, 1013, 1017, 1021, 1025, 1028, 1032, 1036, 1040, 1044, 1048, 1052, 1056,
    1060, 1064, 1068, 1072, 1076, 1080, 1084, 1088, 1092, 1096, 1100, 1104, 1108, 1112, 1116, 1120,
    1124, 1128, 1132, 1137, 1141, 1145, 1149, 1153, 1157, 1162, 1166, 1170, 1174, 1178, 1183, 1187,
    1191, 1195, 1200, 1204, 1208, 1212, 1217, 1221, 1225, 1230, 1234, 1238, 1243, 1247, 1251, 1256,
    1260, 1264, 1269, 1273, 1278, 1282, 1287, 1291, 1295, 1300, 1304, 1309, 1313, 1318, 1322, 1327,
    1331, 1336, 1340, 1345, 1350, 1354, 1359, 1363, 1368, 1372, 1377, 1382, 1386, 1391, 1396, 1400,
    1405, 1410, 1414, 1419, 1424, 1428, 1433, 1438, 1443, 1447, 1452, 1457, 1462, 1466, 1471, 1476,
    1481, 1486, 1490, 1495, 1500, 1505, 1510, 1515, 1520, 1524, 1529, 1534, 1539, 1544, 1549, 1554,
    1559, 1564, 1569, 1574, 1579, 1584, 1589, 1594, 1599, 1604, 1609, 1614, 1619, 1624, 1629, 1634,
    1639, 1644, 1649, 1655, 1660, 1665, 1670, 1675, 1680, 1685, 1691, 1696, 1701, 1706, 1711, 1717,
    1722, 1727, 1732, 1738, 1743, 1748, 1753, 1759, 1764, 1769, 1775, 1780, 1785, 1791, 1796, 1801,
    1807, 1812, 1818, 1823, 1828, 1834, 1839, 1845, 1850, 1856, 1861, 1867, 1872, 1878, 1883, 1889,
    1894, 1900, 1905, 1911, 1916, 1922, 1927, 1933, 1939, 1944, 1950, 1956, 1961, 1967, 1972, 1978,
    1984, 1989, 1995, 2001, 2007, 2012, 2018, 2024, 2030, 2035, 2041, 2047, 2053, 2058, 2064, 2070,
    2076, 2082, 2087, 2093, 2099, 2105, 2111, 2117, 2123, 2129, 2135, 2140, 2146, 2152, 2158, 2164,
    2170, 2176, 2182, 2188, 2194, 2200, 2206, 2212, 2218, 2224, 2231, 2237, 2243, 2249, 2255, 2261,
    2267, 2273, 2279, 2286, 2292, 2298, 2304, 2310, 2317, 2323, 2329, 2335, 2341, 2348, 2354, 2360,
    2366, 2373, 2379, 2385, 2392, 2398, 2404, 2411, 2417, 2423, 2430, 2436, 2443, 2449, 2455, 2462,
    2468, 2475, 2481, 2488, 2494, 2501, 2507, 2514, 2520, 2527, 2533, 2540, 2546, 2553, 2559, 2566,
    2572, 2579, 2586, 2592, 2599, 2605, 2612, 2619, 2625, 2632, 2639, 2645, 2652, 2659, 2666, 2672,
    2679, 2686, 2693, 2699, 2706, 2713, 2720, 2726, 2733, 2740, 2747, 2754, 2761, 2767, 2774, 2781,
    2788, 2795, 2802, 2809, 2816, 2823, 2830, 2837, 2844, 2850, 2857, 2864, 2871, 2878, 2885, 2893,
    2900, 2907, 2914, 2921, 2928, 2935, 2942, 2949, 2956, 2963, 2970, 2978, 2985, 2992, 2999, 3006,
    3013, 3021, 3028, 3035, 3042, 3049, 3057, 3064, 3071, 3078, 3086, 3093, 3100, 3108, 3115, 3122,
    3130, 3137, 3144, 3152, 3159, 3166, 3174, 3181, 3189, 3196, 3204, 3211, 3218, 3226, 3233, 3241,
    3248, 3256, 3263, 3271, 3278, 3286, 3294, 3301, 3309, 3316, 3324, 3331, 3339, 3347, 3354, 3362,
    3370, 3377, 3385, 3393, 3400, 3408, 3416, 3423, 3431, 3439, 3447, 3454, 3462, 3470, 3478, 3486,
    3493, 3501, 3509, 3517, 3525, 3533, 3540, 3548, 3556, 3564, 3572, 3580, 3588, 3596, 3604, 3612,
    3620, 3628, 3636, 3644, 3652, 3660, 3668, 3676, 3684, 3692, 3700, 3708, 3716, 3724, 3732, 3740,
    3749, 3757, 3765, 3773, 3781, 3789, 3798, 3806, 3814, 3822, 3830, 3839, 3847, 3855, 3863, 3872,
    3880, 3888, 3897, 3905, 3913, 3922, 3930, 3938, 3947, 3955, 3963, 3972, 3980, 3989, 3997, 4006,
    4014, 4022, 4031, 4039, 4048, 4056, 4064, 4095, 4095, 4095, 4095, 4095, 4095, 4095, 4095, 4095};

std::uint16_t U16(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}
std::uint32_t U32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
         (static_cast<std::uint32_t>(b[at + 2]) << 16) | (static_cast<std::uint32_t>(b[at + 3]) << 24);
}
std::int32_t I32(const std::vector<std::uint8_t>& b, std::size_t at) { return static_cast<std::int32_t>(U32(b, at)); }
std::uint64_t U64(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint64_t>(U32(b, at)) | (static_cast<std::uint64_t>(U32(b, at + 4)) << 32);
}

std::string Str(std::uint64_t v) { return std::to_string(v); }

}  // namespace

CineVideoSource::CineVideoSource(const std::string& path) : path_(path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) Fail("cannot open: not a file");
  file_size_ = std::filesystem::file_size(path, error);
  if (error) Fail("cannot read its size: " + error.message());
  file_.open(path, std::ios::binary);
  if (!file_) Fail("cannot open for reading");
  ReadHeaders();
  DeriveInfo();
}

void CineVideoSource::Fail(const std::string& what) const { throw InputError::In(path_, what); }

std::string CineVideoSource::FrameName(int index) const {
  return "frame " + std::to_string(index) + " (image " + std::to_string(ImageNumber(index)) + ")";
}

std::vector<std::uint8_t> CineVideoSource::ReadBytes(std::uint64_t offset, std::uint64_t count,
                                                     const std::string& what) {
  // Written so that no sum can wrap: offsets come from the file and may be anything.
  if (count > file_size_ || offset > file_size_ - count) {
    Fail(what + " (" + Str(count) + " bytes at byte " + Str(offset) + ") runs past the end of the file (" +
         Str(file_size_) + " bytes): truncated or corrupt file");
  }
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(count));
  file_.clear();
  file_.seekg(static_cast<std::streamoff>(offset));
  file_.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(count));
  if (!file_ || static_cast<std::uint64_t>(file_.gcount()) != count) {
    Fail("cannot read " + what + " (" + Str(count) + " bytes at byte " + Str(offset) + ")");
  }
  return bytes;
}

void CineVideoSource::ReadHeaders() {
  if (file_size_ < kFileHeaderBytes) {
    Fail("only " + Str(file_size_) + " bytes, shorter than the 44-byte cine file header: truncated or not a .cine");
  }
  const auto head = ReadBytes(0, kFileHeaderBytes, "the cine file header");
  const bool ci = head[0] == 'C' && head[1] == 'I';
  off_setup_ = U32(head, 28);
  // hypercine's writer leaves Type at 0 and writes no SETUP; anything else must say "CI".
  header_.hypercine_layout = head[0] == 0 && head[1] == 0 && off_setup_ == 0;
  if (!ci && !header_.hypercine_layout) {
    Fail("not a Phantom cine file: it starts with bytes " + Str(head[0]) + " " + Str(head[1]) + ", not \"CI\"");
  }
  const std::uint16_t header_size = U16(head, 2);
  if (header_size < kFileHeaderBytes) Fail("Headersize " + Str(header_size) + " is below the 44 bytes of the cine file header (corrupt header)");
  header_.compression = U16(head, 4);
  header_.version = U16(head, 6);
  header_.first_movie_image = I32(head, 8);
  header_.total_image_count = U32(head, 12);
  header_.first_image_no = I32(head, 16);
  const std::uint32_t image_count = U32(head, 20);
  const std::uint32_t off_image_header = U32(head, 24);
  const std::uint32_t off_image_offsets = U32(head, 32);
  if (image_count == 0) Fail("ImageCount is 0: the file holds no images");
  if (image_count > static_cast<std::uint32_t>(std::numeric_limits<int>::max())) Fail("ImageCount " + Str(image_count) + " is out of range");
  header_.image_count = image_count;
  if (header_.compression != 0) {
    Fail("Compression " + Str(static_cast<std::uint64_t>(header_.compression)) +
         " (1: JPEG, 2: uninterpolated colour) is not supported; only grey, uncompressed cines are read");
  }

  const auto bitmap = ReadBytes(off_image_header, kBitmapHeaderBytes, "the BITMAPINFOHEADER");
  if (U32(bitmap, 0) < kBitmapHeaderBytes) Fail("biSize " + Str(U32(bitmap, 0)) + " is below 40 (corrupt BITMAPINFOHEADER)");
  header_.bi_width = I32(bitmap, 4);
  header_.bi_height = I32(bitmap, 8);
  header_.bi_bit_count = U16(bitmap, 14);
  header_.bi_compression = U32(bitmap, 16);
  header_.bi_size_image = U32(bitmap, 20);
  header_.bi_clr_important = U32(bitmap, 36);

  if (!header_.hypercine_layout) {
    ReadSetup();
    const std::uint64_t setup_end = static_cast<std::uint64_t>(off_setup_) + static_cast<std::uint64_t>(header_.setup_length);
    if (setup_end < off_image_offsets) ReadTaggedBlocks(setup_end, off_image_offsets);
  }
  ReadImageOffsets(off_image_offsets);
}

void CineVideoSource::ReadSetup() {
  if (off_setup_ == 0) Fail("OffSetup is 0: a \"CI\" file must have a SETUP block");
  const auto mark = ReadBytes(static_cast<std::uint64_t>(off_setup_) + kSetupMarkOffset, 4, "the SETUP header");
  if (mark[0] != 'S' || mark[1] != 'T') Fail("the SETUP block at byte " + Str(off_setup_) + " lacks its \"ST\" mark (corrupt or misplaced SETUP)");
  header_.setup_length = U16(mark, 2);
  if (static_cast<std::uint64_t>(header_.setup_length) < kSetupMarkOffset + 4) {
    Fail("SETUP.Length " + Str(static_cast<std::uint64_t>(header_.setup_length)) + " is shorter than the SETUP fields up to Length (corrupt SETUP)");
  }
  const auto setup = ReadBytes(off_setup_, static_cast<std::uint64_t>(header_.setup_length), "the SETUP block");
  const auto has = [&](std::uint64_t offset, std::uint64_t bytes) { return offset + bytes <= setup.size(); };
  // FrameRate16 was replaced by the 32-bit FrameRate (in files whose SETUP reaches it).
  header_.setup_frame_rate_hz = U16(setup, 0);
  if (has(kSetupFrameRateOffset, 4) && U32(setup, kSetupFrameRateOffset) != 0) {
    header_.setup_frame_rate_hz = U32(setup, kSetupFrameRateOffset);
  }
  // The low byte is the colour filter array code (0: grey); the high byte flags grey heads.
  if (has(kSetupCfaOffset, 4) && (U32(setup, kSetupCfaOffset) & 0xFFu) != 0) {
    Fail("a colour camera's file (SETUP.CFA " + Str(U32(setup, kSetupCfaOffset) & 0xFFu) + "); only grey cines are read");
  }
  if (has(kSetupRealBppOffset, 4)) header_.real_bpp = static_cast<int>(std::min<std::uint32_t>(U32(setup, kSetupRealBppOffset), 64));
}

void CineVideoSource::ReadTaggedBlocks(std::uint64_t begin, std::uint64_t end) {
  std::uint64_t at = begin;
  while (at + 8 <= end) {
    const auto head = ReadBytes(at, 8, "a tagged information block");
    const std::uint32_t size = U32(head, 0);
    const std::uint16_t type = U16(head, 4);
    if (size < 8) Fail("the tagged block at byte " + Str(at) + " has BlockSize " + Str(size) + ", below its own 8-byte head (corrupt block)");
    if (size > end - at) {
      Fail("the tagged block (type " + Str(type) + ", " + Str(size) + " bytes at byte " + Str(at) +
           ") runs into the image-offset table at byte " + Str(end) + " (corrupt block)");
    }
    if (type == kTimeOnlyBlock) {
      const std::uint64_t stamps = (size - 8) / 8;
      const auto count = static_cast<std::uint64_t>(header_.image_count);
      if (stamps < count) Fail("the time-only block holds " + Str(stamps) + " timestamps for " + Str(count) + " images (corrupt block)");
      const auto data = ReadBytes(at + 8, count * 8, "the time-only block");
      timestamps_.resize(static_cast<std::size_t>(count));
      // Each TIME64: fractions (2^-32 s, the two low bits flag IRIG sync and the event input), then seconds.
      for (std::size_t i = 0; i < timestamps_.size(); ++i) timestamps_[i] = U64(data, 8 * i) & ~std::uint64_t{3};
      header_.has_timestamps = true;
    }
    // pims stops at the range-data block: what follows it is not documented.
    if (type == kRangeDataBlock) break;
    at += size;
  }
}

void CineVideoSource::ReadImageOffsets(std::uint64_t table_offset) {
  const auto count = static_cast<std::uint64_t>(header_.image_count);
  const auto table = ReadBytes(table_offset, count * 8, "the image-offset table (" + Str(count) + " entries)");
  image_offsets_.resize(static_cast<std::size_t>(count));
  // The smallest image: an annotation head (none in hypercine's files) and at least a byte.
  const std::uint64_t smallest = header_.hypercine_layout ? 1 : kAnnotationHeadBytes;
  for (std::size_t i = 0; i < image_offsets_.size(); ++i) {
    const auto offset = static_cast<std::int64_t>(U64(table, 8 * i));
    if (offset < 0 || static_cast<std::uint64_t>(offset) > file_size_ - std::min(file_size_, smallest)) {
      Fail("the image-offset table puts " + FrameName(static_cast<int>(i)) + " at byte " + std::to_string(offset) +
           ", outside the file (" + Str(file_size_) + " bytes): truncated or corrupt file");
    }
    image_offsets_[i] = offset;
  }
}

void CineVideoSource::DeriveInfo() {
  const std::int64_t width = header_.bi_width;
  const std::int64_t height = std::abs(static_cast<std::int64_t>(header_.bi_height));
  if (width < 1 || width > kMaxSide || height < 1 || height > kMaxSide) {
    Fail("image size " + std::to_string(header_.bi_width) + "x" + std::to_string(header_.bi_height) +
         " in the BITMAPINFOHEADER is out of range (corrupt header)");
  }
  const auto pixels = static_cast<std::uint64_t>(width * height);
  const auto declared = static_cast<std::uint64_t>(header_.bi_size_image);
  const std::string size_text = std::to_string(width) + "x" + std::to_string(height);
  std::string format_text;
  if (header_.bi_compression == kBiRgb && (header_.bi_bit_count == 8 || header_.bi_bit_count == 16)) {
    format_ = header_.bi_bit_count == 8 ? PixelFormat::kGrey8 : PixelFormat::kGrey16;
    bottom_up_ = header_.bi_height > 0;
    const std::uint64_t row = static_cast<std::uint64_t>(width) * (header_.bi_bit_count / 8);
    const std::uint64_t padded = (row + 3) / 4 * 4;  // a BMP pads rows to 4 bytes; Phantom widths rarely need it
    if (declared == 0 || declared == row * static_cast<std::uint64_t>(height)) {
      row_stride_ = row;
    } else if (declared == padded * static_cast<std::uint64_t>(height)) {
      row_stride_ = padded;
    } else {
      Fail("biSizeImage " + Str(declared) + " fits neither " + size_text + " at " + std::to_string(header_.bi_bit_count) +
           " bits nor rows padded to 4 bytes (corrupt header)");
    }
    image_bytes_ = row_stride_ * static_cast<std::uint64_t>(height);
  } else if (header_.bi_compression == kBiPacked10) {
    format_ = PixelFormat::kPacked10;
    bottom_up_ = false;
    image_bytes_ = (pixels * 10 + 7) / 8;
    if (declared != 0 && declared != image_bytes_) {
      Fail("biSizeImage " + Str(declared) + " is not the " + Str(image_bytes_) + " bytes of a " + size_text +
           " 10-bit packed image (corrupt header)");
    }
  } else if (header_.bi_compression == kBiPacked12) {
    Fail("12-bit packed images (biCompression 1024) are not supported: no sample file to test them on");
  } else {
    Fail("biCompression " + Str(static_cast<std::uint64_t>(header_.bi_compression)) + " with biBitCount " +
         std::to_string(header_.bi_bit_count) + " is not a grey format this reader decodes (8-bit, 16-bit, P10)");
  }

  info_.width = static_cast<int>(width);
  info_.height = static_cast<int>(height);
  info_.frame_count = static_cast<int>(header_.image_count);
  info_.first_frame_number = header_.first_image_no;
  if (format_ == PixelFormat::kGrey8) {
    info_.bit_depth = 8;
  } else if (format_ == PixelFormat::kPacked10) {
    info_.bit_depth = 12;
  } else if (header_.real_bpp >= 8 && header_.real_bpp <= 16) {
    info_.bit_depth = header_.real_bpp;
  } else {
    // No SETUP (hypercine) or no RealBPP: Phantom sets biClrImportant to 2^RealBPP.
    info_.bit_depth = 16;
    for (int bits = 8; bits <= 16; ++bits) {
      if (header_.bi_clr_important == (1L << bits)) info_.bit_depth = bits;
    }
  }

  // SETUP.FrameRate is the recording rate. PCC can save every n-th image ("decimation") and keep
  // that rate, so where the timestamps say the images are n times further apart (n an integer,
  // within 1 %) the file's rate is FrameRate / n; timestamps far from any such ratio win outright.
  double rate = static_cast<double>(header_.setup_frame_rate_hz);
  if (timestamps_.size() >= 2 && timestamps_.back() > timestamps_.front()) {
    const double span_s = static_cast<double>(timestamps_.back() - timestamps_.front()) / 4294967296.0;
    const double measured = static_cast<double>(timestamps_.size() - 1) / span_s;
    const double ratio = rate > 0 ? rate / measured : 0.0;
    const double n = std::round(ratio);
    if (n >= 1 && std::abs(ratio / n - 1) <= 0.01) {
      rate /= n;
    } else {
      rate = measured;
    }
  }
  info_.frame_rate_hz = rate;

  std::string what = format_ == PixelFormat::kGrey8    ? "8-bit grey"
                     : format_ == PixelFormat::kGrey16 ? "16-bit grey, " + std::to_string(info_.bit_depth) + " significant bits"
                                                       : "10-bit packed P10, linearised to 12 bits";
  info_.description = std::string(header_.hypercine_layout ? "hypercine-written cine" : "Phantom cine") + " (" + what +
                      ", " + size_text + ", images " + std::to_string(header_.first_image_no) + ".." +
                      std::to_string(header_.first_image_no + header_.image_count - 1) + ")";
}

void CineVideoSource::CheckIndex(int index) const {
  if (index < 0 || index >= info_.frame_count) {
    Fail("frame " + std::to_string(index) + " is out of range 0.." + std::to_string(info_.frame_count - 1));
  }
}

VideoFrame CineVideoSource::Frame(int index) { return Decode(index, true); }
VideoFrame CineVideoSource::StoredFrame(int index) { return Decode(index, false); }

VideoFrame CineVideoSource::Decode(int index, bool apply_table) {
  CheckIndex(index);
  const auto start = static_cast<std::uint64_t>(image_offsets_[static_cast<std::size_t>(index)]);
  std::uint64_t pixels_at = start;
  if (!header_.hypercine_layout) {
    const auto head = ReadBytes(start, 4, FrameName(index) + "'s annotation");
    const std::uint32_t annotation_size = U32(head, 0);
    if (annotation_size < kAnnotationHeadBytes) {
      Fail(FrameName(index) + ": AnnotationSize " + Str(annotation_size) + " is below the 8 bytes of its own fields (corrupt image header)");
    }
    pixels_at = start + annotation_size;  // no wrap: start < 2^63 and the size is 32-bit
    const auto image_size = U32(ReadBytes(pixels_at - 4, 4, FrameName(index) + "'s annotation"), 0);
    if (image_size < image_bytes_) {
      Fail(FrameName(index) + ": its annotation gives ImageSize " + Str(image_size) + ", but a " + std::to_string(info_.width) +
           "x" + std::to_string(info_.height) + " image takes " + Str(image_bytes_) + " bytes (corrupt image header)");
    }
  }
  const auto data = ReadBytes(pixels_at, image_bytes_, FrameName(index) + "'s pixels");

  VideoFrame frame;
  frame.width = info_.width;
  frame.height = info_.height;
  frame.pixels.resize(static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height));
  const auto w = static_cast<std::size_t>(frame.width);
  const auto h = static_cast<std::size_t>(frame.height);
  if (format_ == PixelFormat::kPacked10) {
    frame.bit_depth = apply_table ? 12 : 10;
    // Pixel i holds bits 10i .. 10i+9 of the image, most significant first; the two bytes from
    // bit 10i always lie inside the ceil(10n/8) bytes read.
    for (std::size_t i = 0; i < frame.pixels.size(); ++i) {
      const std::size_t bit = 10 * i;
      const auto pair = static_cast<unsigned>((data[bit / 8] << 8) | data[bit / 8 + 1]);
      const auto code = static_cast<std::uint16_t>((pair >> (6 - bit % 8)) & 0x3FFu);
      frame.pixels[i] = apply_table ? kP10To12Bit[code] : code;
    }
    return frame;
  }
  frame.bit_depth = info_.bit_depth;
  const auto stride = static_cast<std::size_t>(row_stride_);
  // RealBPP promises values below 2^RealBPP; a corrupt file's larger values are clamped so that
  // 8-bit views (value >> (bits - 8)) stay in range.
  const auto top = static_cast<std::uint16_t>((1u << frame.bit_depth) - 1);
  for (std::size_t y = 0; y < h; ++y) {
    const std::size_t row = (bottom_up_ ? h - 1 - y : y) * stride;
    std::uint16_t* out = frame.pixels.data() + y * w;
    if (format_ == PixelFormat::kGrey8) {
      for (std::size_t x = 0; x < w; ++x) out[x] = data[row + x];
    } else {
      for (std::size_t x = 0; x < w; ++x) out[x] = std::min(top, U16(data, row + 2 * x));
    }
  }
  return frame;
}

double CineVideoSource::TimeOfFrameS(int index) const {
  CheckIndex(index);
  if (timestamps_.empty()) return VideoSource::TimeOfFrameS(index);
  // Differences of the 32.32 fixed-point stamps keep sub-nanosecond precision.
  const auto ticks = static_cast<std::int64_t>(timestamps_[static_cast<std::size_t>(index)] - timestamps_.front());
  return static_cast<double>(ticks) / 4294967296.0;
}

std::unique_ptr<VideoSource> OpenCineVideo(const std::string& path) { return std::make_unique<CineVideoSource>(path); }

}  // namespace hoverlab
