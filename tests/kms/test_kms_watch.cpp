// test_kms_watch.cpp: the hotplug watcher's epoll plumbing, with a pipe standing in for the DRM
// fd: Display::fd() must poll readable for page-flip events and for the periodic tick, and
// hotplug_watch_poll() must say which one fired and drain the tick.
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include "kms/kms_hotplug.h"

namespace {
bool readable(int fd, int timeout_ms) {
    pollfd p{fd, POLLIN, 0};
    return poll(&p, 1, timeout_ms) == 1 && (p.revents & POLLIN);
}
} // namespace

TEST(KmsWatch, EpollFdWakesForDrmAndTimer) {
    int pipe_fds[2];
    ASSERT_EQ(pipe(pipe_fds), 0);
    pl::HotplugWatch watch;
    std::string error;
    ASSERT_TRUE(pl::hotplug_watch_open(pipe_fds[0], &watch, &error)) << error;
    ASSERT_GE(watch.epoll_fd, 0);

    // The "DRM fd" becomes readable: the epoll fd does too, and poll says which.
    ASSERT_EQ(write(pipe_fds[1], "x", 1), 1);
    ASSERT_TRUE(readable(watch.epoll_fd, 1000));
    pl::HotplugWakeup w = pl::hotplug_watch_poll(&watch);
    EXPECT_TRUE(w.drm_readable);
    char c;
    ASSERT_EQ(read(pipe_fds[0], &c, 1), 1);

    // With the DRM fd drained, the next wakeup is the tick (period kHotplugTickNs), and reading
    // it clears it so the loop does not spin.
    bool ticked = false;
    for (int i = 0; i < 4 && !ticked; ++i) {
        ASSERT_TRUE(readable(watch.epoll_fd, 1000));
        w = pl::hotplug_watch_poll(&watch);
        EXPECT_FALSE(w.drm_readable);
        ticked = w.tick;
    }
    EXPECT_TRUE(ticked);
    EXPECT_FALSE(readable(watch.epoll_fd, 0));

    pl::hotplug_watch_close(&watch);
    EXPECT_EQ(watch.epoll_fd, -1);
    close(pipe_fds[0]);
    close(pipe_fds[1]);
}
