#include "xvfb.h"

#include "image/read_image.h"

#include <csignal>
#include <fcntl.h>
#include <poll.h>
#include <stdexcept>
#include <unistd.h>

namespace rt::test {

namespace {

// Generous: Xvfb starts in well under a second, but the machine may be loaded.
constexpr int startSeconds = 60;

std::string readDisplayNumber(int fd) {
    std::string number;
    pollfd ready{fd, POLLIN, 0};
    while (number.empty() || number.back() != '\n') {
        if (::poll(&ready, 1, startSeconds * 1000) <= 0) break;
        char c = 0;
        if (::read(fd, &c, 1) != 1) break;
        number += c;
    }
    if (number.empty() || number.back() != '\n') return {};
    number.pop_back();
    return number;
}

}  // namespace

Xvfb::Xvfb() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
    ::fcntl(fds[1], F_SETFD, 0);  // only the write end goes to Xvfb
    try {
        server_ = std::make_unique<Process>(std::vector<std::string>{
            "Xvfb", "-displayfd", std::to_string(fds[1]), "-screen", "0", "2048x1536x24",
            "-nolisten", "tcp", "-noreset"});
    } catch (...) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw;
    }
    ::close(fds[1]);
    const std::string number = readDisplayNumber(fds[0]);
    ::close(fds[0]);
    if (number.empty())
        throw std::runtime_error("Xvfb did not start (is the xvfb package installed?): " +
                                 server_->err());
    display_ = ":" + number;
}

Xvfb::~Xvfb() {
    ::kill(server_->pid(), SIGTERM);
    waitUntil([this] { return !server_->running(); }, startSeconds);
}

ProcessResult Xvfb::run(const std::vector<std::string>& argv) const {
    return Process(argv, environment()).wait();
}

std::optional<XWindow> XWindow::find(const Xvfb& x) {
    const ProcessResult found = x.run({"xdotool", "search", "--classname", "raytrace"});
    if (found.exitCode != 0 || found.out.empty()) return std::nullopt;
    // One id a line; the preview has one window.
    std::string id = found.out.substr(0, found.out.find('\n'));
    return XWindow(x, id);
}

std::string XWindow::title() const {
    std::string name = x_->run({"xdotool", "getwindowname", id_}).out;
    if (!name.empty() && name.back() == '\n') name.pop_back();
    return name;
}

std::optional<Image> XWindow::screenshot() const {
    const std::filesystem::path path = x_->scratch("screenshot.png");
    std::filesystem::remove(path);
    if (x_->run({"import", "-window", id_, "png:" + path.string()}).exitCode != 0)
        return std::nullopt;
    try {
        return readImage(path);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

void XWindow::xdotool(std::vector<std::string> arguments) const {
    arguments.insert(arguments.begin(), "xdotool");
    const ProcessResult result = x_->run(arguments);
    if (result.exitCode != 0) throw std::runtime_error(arguments[1] + " failed: " + result.err);
}

void XWindow::key(const std::string& keysym) const { xdotool({"key", "--window", id_, keysym}); }
void XWindow::press(const std::string& keysym) const {
    xdotool({"keydown", "--window", id_, keysym});
}

void XWindow::resize(int width, int height) const {
    xdotool({"windowsize", id_, std::to_string(width), std::to_string(height)});
}

void XWindow::unmap() const { xdotool({"windowunmap", id_}); }
void XWindow::map() const { xdotool({"windowmap", id_}); }

}  // namespace rt::test
