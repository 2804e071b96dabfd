// Runs the editor as a user would leave it, under an X display (xvfb-run): starts
// `mimicface edit ARGS...`, waits for its window, lets it idle, optionally moves the pointer
// across the window (real X events, as a mouse would send), then closes the window through the
// window manager protocol (WM_DELETE_WINDOW, as the close button does) and waits for the editor
// to exit. Prints the editor's CPU time while idle (user + system, the whole process, from
// /proc/PID/stat) and, with --move, while the pointer moved.
//
//   idle_probe [--move] SETTLE_SECONDS IDLE_SECONDS MIMICFACE edit ARGS...
//
// Exit status: the editor's, or 3 when the window never showed or the editor did not exit.

#include <X11/Xatom.h>
#include <X11/Xlib.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace {

void sleepSeconds(double s) {
    std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

// Clock ticks of CPU time the process has used (fields 14 and 15 of /proc/PID/stat).
long cpuTicks(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t close = stat.rfind(')');  // the command name may hold spaces
    if (close == std::string::npos) return -1;
    std::vector<std::string> fields;
    size_t at = close + 2;
    while (at < stat.size()) {
        const size_t end = stat.find(' ', at);
        fields.push_back(stat.substr(at, end - at));
        if (end == std::string::npos) break;
        at = end + 1;
    }
    // fields[0] is field 3 (state): utime and stime are fields 14 and 15.
    return fields.size() > 12 ? std::stol(fields[11]) + std::stol(fields[12]) : -1;
}

double cpuSeconds(long ticks) {
    return double(ticks) / double(sysconf(_SC_CLK_TCK));
}

// The top-level window whose name starts with "MimicFace".
std::optional<Window> findEditorWindow(Display* display) {
    Window root = DefaultRootWindow(display), parent = 0, *children = nullptr;
    unsigned int count = 0;
    if (!XQueryTree(display, root, &root, &parent, &children, &count)) return std::nullopt;
    std::optional<Window> found;
    for (unsigned int i = 0; i < count && !found; ++i) {
        char* name = nullptr;
        if (XFetchName(display, children[i], &name) && name) {
            if (std::strncmp(name, "MimicFace", 9) == 0) found = children[i];
            XFree(name);
        }
    }
    if (children) XFree(children);
    return found;
}

void closeWindow(Display* display, Window window) {
    XEvent event{};
    event.xclient.type = ClientMessage;
    event.xclient.window = window;
    event.xclient.message_type = XInternAtom(display, "WM_PROTOCOLS", False);
    event.xclient.format = 32;
    event.xclient.data.l[0] = long(XInternAtom(display, "WM_DELETE_WINDOW", False));
    event.xclient.data.l[1] = CurrentTime;
    XSendEvent(display, window, False, NoEventMask, &event);
    XFlush(display);
}

}  // namespace

int main(int argc, char** argv) {
    int arg = 1;
    const bool move = argc > arg && std::strcmp(argv[arg], "--move") == 0;
    if (move) ++arg;
    if (argc < arg + 3) {
        std::fprintf(stderr, "usage: idle_probe [--move] SETTLE_SECONDS IDLE_SECONDS MIMICFACE edit ARGS...\n");
        return 2;
    }
    const double settle = std::atof(argv[arg]), idle = std::atof(argv[arg + 1]);
    char** command = argv + arg + 2;

    Display* display = XOpenDisplay(nullptr);
    if (!display) {
        std::fprintf(stderr, "idle_probe: no X display\n");
        return 3;
    }
    const pid_t pid = fork();
    if (pid == 0) {
        execv(command[0], command);
        std::perror("idle_probe: exec");
        _exit(127);
    }
    std::optional<Window> window;
    for (int k = 0; k < 600 && !window; ++k, sleepSeconds(0.1)) window = findEditorWindow(display);
    int status = 0;
    if (!window) {
        std::fprintf(stderr, "idle_probe: the editor's window did not show\n");
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        return 3;
    }
    sleepSeconds(settle);  // start-up: pipelines, the first frames
    const long before = cpuTicks(pid);
    sleepSeconds(idle);
    const long idled = cpuTicks(pid);
    std::printf("idle_probe: %.3f s of CPU in %.1f s idle\n", cpuSeconds(idled - before), idle);
    if (move) {
        XWindowAttributes attributes;
        XGetWindowAttributes(display, *window, &attributes);
        for (int step = 0; step <= 20; ++step, sleepSeconds(0.05)) {
            XWarpPointer(display, None, *window, 0, 0, 0, 0, attributes.width / 2 + 8 * step, attributes.height / 2);
            XFlush(display);
        }
        sleepSeconds(0.5);
        std::printf("idle_probe: %.3f s of CPU while the pointer moved\n", cpuSeconds(cpuTicks(pid) - idled));
    }
    std::fflush(stdout);
    closeWindow(display, *window);
    for (int k = 0; k < 300; ++k, sleepSeconds(0.1))
        if (waitpid(pid, &status, WNOHANG) == pid) {
            XCloseDisplay(display);
            return WIFEXITED(status) ? WEXITSTATUS(status) : 3;
        }
    std::fprintf(stderr, "idle_probe: the editor did not exit after its window was closed\n");
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return 3;
}
