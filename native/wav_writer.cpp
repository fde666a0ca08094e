#include "wav_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>

namespace splinelab::native {
namespace {

void put(std::string& out, std::uint32_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

}  // namespace

bool write_stereo_wav(const std::string& path, const std::vector<float>& stereo, int sample_rate) {
    if (sample_rate <= 0) return false;
    constexpr std::uint32_t kChannels = 2, kBytesPerSample = 2;
    const auto data_bytes = static_cast<std::uint32_t>(stereo.size() * kBytesPerSample);
    std::string out;
    out += "RIFF";
    put(out, 36 + data_bytes, 4);
    out += "WAVEfmt ";
    put(out, 16, 4);  // the PCM format chunk's size
    put(out, 1, 2);   // PCM
    put(out, kChannels, 2);
    put(out, static_cast<std::uint32_t>(sample_rate), 4);
    put(out, static_cast<std::uint32_t>(sample_rate) * kChannels * kBytesPerSample, 4);  // bytes per second
    put(out, kChannels * kBytesPerSample, 2);                                            // bytes per frame
    put(out, 8 * kBytesPerSample, 2);
    out += "data";
    put(out, data_bytes, 4);
    for (const float s : stereo) {
        const auto v = static_cast<std::int16_t>(std::lround(std::clamp(double(s), -1.0, 1.0) * 32767.0));
        put(out, static_cast<std::uint16_t>(v), 2);
    }
    std::ofstream file(path, std::ios::binary);
    file.write(out.data(), static_cast<std::streamsize>(out.size()));
    return bool(file);
}

}  // namespace splinelab::native
