// test_gl_robustness.cpp: the display asks for a robust context where EGL offers one, so a GPU
// reset reaches the renderer as GL_CONTEXT_LOST, and the renderer's message names it.
#include <gtest/gtest.h>
#include <GLES3/gl32.h>
#include <GLES2/gl2ext.h>
#include <cstring>
#include "gl_fixture.h"
#include "render/gl_program.h"

namespace pl {
namespace {

bool has_gl_ext(const char* name) {
    const char* list = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    return list && std::strstr(list, name) != nullptr;
}

TEST(GlRobustness, ContextLosesItselfOnResetWhereSupported) {
    ASSERT_TRUE(test::gl_display());
    const GlCaps caps = query_gl_caps();
    const bool supported = (caps.gles_major == 3 && caps.gles_minor >= 2) || has_gl_ext("GL_EXT_robustness") ||
                           has_gl_ext("GL_KHR_robustness");
    if (!supported) GTEST_SKIP() << "no robustness in " << caps.version;
    GLint strategy = 0;
    glGetIntegerv(GL_RESET_NOTIFICATION_STRATEGY, &strategy);
    EXPECT_EQ(strategy, GL_LOSE_CONTEXT_ON_RESET); // Mesa offers EGL_EXT_create_context_robustness
    EXPECT_EQ(glGetGraphicsResetStatus(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(gl_error_message("test"), "");
}

TEST(GlRobustness, ContextLostMessageNamesTheReset) {
    EXPECT_EQ(gl_error_text("view pass", GL_NO_ERROR, GL_NO_ERROR), "");
    EXPECT_EQ(gl_error_text("view pass", GL_INVALID_OPERATION, GL_NO_ERROR), "view pass: GL error 0x0502");
    EXPECT_EQ(gl_error_text("light map pass", GL_CONTEXT_LOST, GL_GUILTY_CONTEXT_RESET),
              "light map pass: GL context lost: the GPU was reset (caused by this context)");
    EXPECT_EQ(gl_error_text("light map pass", GL_CONTEXT_LOST, GL_INNOCENT_CONTEXT_RESET),
              "light map pass: GL context lost: the GPU was reset (caused elsewhere)");
    EXPECT_EQ(gl_error_text("x", GL_CONTEXT_LOST, GL_NO_ERROR), "x: GL context lost: the GPU was reset (cause unknown)");
}

} // namespace
} // namespace pl
