#include "audio_out.hpp"

#include "i18n/translate.hpp"

namespace splinelab::native {

AudioOut::~AudioOut() {
    if (device_) SDL_CloseAudioDevice(device_);
}

std::string AudioOut::play(const ui::AudioClip& clip) {
    if (clip.stereo.empty() || clip.sample_rate <= 0) return {};
    if (device_ && rate_ != clip.sample_rate) {
        SDL_CloseAudioDevice(device_);
        device_ = 0;
    }
    if (!device_) {
        if (!SDL_WasInit(SDL_INIT_AUDIO) && SDL_InitSubSystem(SDL_INIT_AUDIO) != 0)
            return i18n::format(i18n::tr("no audio: {reason}"), {{"reason", SDL_GetError()}});
        SDL_AudioSpec want{};
        want.freq = clip.sample_rate;
        want.format = AUDIO_F32SYS;
        want.channels = 2;
        want.samples = 1024;
        // No allowed changes: SDL converts to what the device really takes.
        device_ = SDL_OpenAudioDevice(nullptr, 0, &want, nullptr, 0);
        if (!device_) return i18n::format(i18n::tr("no audio device: {reason}"), {{"reason", SDL_GetError()}});
        rate_ = clip.sample_rate;
    }
    SDL_ClearQueuedAudio(device_);
    const auto bytes = static_cast<Uint32>(clip.stereo.size() * sizeof(float));
    if (SDL_QueueAudio(device_, clip.stereo.data(), bytes) != 0) return i18n::format(i18n::tr("audio: {reason}"), {{"reason", SDL_GetError()}});
    SDL_PauseAudioDevice(device_, 0);
    return {};
}

}  // namespace splinelab::native
