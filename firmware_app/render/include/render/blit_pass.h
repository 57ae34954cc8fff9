// blit_pass.h: a bare fullscreen textured copy. The benchmark's yardstick: the cheapest frame a
// GPU can draw from a texture, against which the view pass's cost is stated.
#pragma once
#include <string>
#include "render/gl_program.h"

namespace pl {

class BlitPass {
public:
    BlitPass() = default;
    BlitPass(const BlitPass&) = delete;
    BlitPass& operator=(const BlitPass&) = delete;
    ~BlitPass();
    bool init(const GlCaps& caps, std::string* error);
    void draw(unsigned texture, unsigned fb, int width, int height);

private:
    GlProgram program_;
    unsigned vbo_ = 0;
};

} // namespace pl
