// Plays the shell's sound clips (the audio trace) with SDL's queued audio.
// The device opens on the first clip, so a machine without sound (a CI box
// under Xvfb) only ever sees a notice.
#pragma once

#include <string>

#include <SDL.h>

#include "ui/app.hpp"

namespace splinelab::native {

class AudioOut {
public:
    AudioOut() = default;
    AudioOut(const AudioOut&) = delete;
    AudioOut& operator=(const AudioOut&) = delete;
    ~AudioOut();

    // Replaces whatever is still playing. "" on success, else why not.
    std::string play(const ui::AudioClip& clip);

private:
    SDL_AudioDeviceID device_ = 0;
    int rate_ = 0;
};

}  // namespace splinelab::native
