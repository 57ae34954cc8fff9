// blit_pass.cpp: the bare textured blit (see blit_pass.h).
#include "render/blit_pass.h"
#include <GLES2/gl2.h>
#include "render/view_pass.h"

namespace pl {

BlitPass::~BlitPass() {
    if (vbo_) glDeleteBuffers(1, &vbo_);
}

bool BlitPass::init(const GlCaps& caps, std::string* error) {
    if (!program_.build(caps, {"fullscreen.vert.glsl"}, {"blit.frag.glsl"}, "", {"a_ndc"}, error)) return false;
    vbo_ = make_fullscreen_triangle();
    return true;
}

void BlitPass::draw(unsigned texture, unsigned fb, int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glViewport(0, 0, width, height);
    glDisable(GL_BLEND);
    glUseProgram(program_.id());
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    glUniform1i(program_.uniform("u_image"), 0);
    glUniform3f(program_.uniform("u_forward"), 0.f, 0.f, -1.f);
    glUniform3f(program_.uniform("u_right"), 1.f, 0.f, 0.f);
    glUniform3f(program_.uniform("u_up"), 0.f, 1.f, 0.f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

} // namespace pl
