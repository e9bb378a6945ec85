#include "summary.h"

#include "peers.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace rt::bench {

namespace {

bool sameCase(const BenchCase& a, const BenchCase& b) {
    return a.group == b.group && a.scene == b.scene && a.method == b.method && a.sampling == b.sampling;
}

std::string samplingLabel(const Sampling& s) {
    char text[32];
    if (s.adaptive) std::snprintf(text, sizeof text, "adaptive %g", double(s.threshold));
    else std::snprintf(text, sizeof text, "%d", samplesPerPixel(s));
    return text;
}

}  // namespace

void printSummary(const Plan& plan, const std::vector<Measurement>& measurements, std::ostream& out) {
    char line[256];
    std::snprintf(line, sizeof line, "%-16s %-10s %-5s %-8s %-12s %11s %8s %7s %9s %8s\n", "scene",
                  "group", "peer", "method", "spp", "median ms", "x cpu", "rays/px", "bad %",
                  "PSNR dB");
    out << line;
    for (const Measurement& m : measurements) {
        const Scene& scene = plan.scenes[m.what.scene].scene;
        double ratio = NAN;
        for (const Measurement& r : measurements)
            if (r.what.peer == referencePeer && sameCase(r.what, m.what)) ratio = m.medianMs / r.medianMs;
        const double raysPerPixel = double(m.primaryRays) / (double(scene.width) * scene.height);
        std::string bad = "", psnr = "";
        if (m.sampling) {
            char text[32];
            std::snprintf(text, sizeof text, "%.3f", 100 * m.sampling->badFraction);
            bad = text;
            std::snprintf(text, sizeof text, "%.1f", m.sampling->psnr);
            psnr = text;
        }
        std::snprintf(line, sizeof line, "%-16s %-10s %-5s %-8s %-12s %11.2f %8.2f %7.2f %9s %8s\n",
                      plan.scenes[m.what.scene].name.c_str(), m.what.group.c_str(),
                      m.what.peer.c_str(), std::string(methodInfo(m.what.method).name).c_str(),
                      samplingLabel(m.what.sampling).c_str(), m.medianMs, ratio, raysPerPixel,
                      bad.c_str(), psnr.c_str());
        out << line;
    }
}

}  // namespace rt::bench
