// How long yaml-cpp's parser alone takes over a file (every event handled by a
// handler that does nothing): the floor under `flypath check` and `sample`'s
// load time, whatever the loader builds (issue 12, docs/benchmarks.md "Path
// scale"). Usage: yaml_scan_time FILE.yaml
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace {

class CountEvents : public YAML::EventHandler {
  public:
    long events = 0;

    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override { ++events; }
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override { ++events; }
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {
        ++events;
    }
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {
        ++events;
    }
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {
        ++events;
    }
    void OnMapEnd() override {}
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: yaml_scan_time FILE.yaml\n");
        return 2;
    }
    std::ifstream file(argv[1], std::ios::binary);
    if (!file) {
        std::fprintf(stderr, "yaml_scan_time: cannot read %s\n", argv[1]);
        return 2;
    }
    std::stringstream text;
    text << file.rdbuf();
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpuStart = std::clock();
    CountEvents handler;
    YAML::Parser parser(text);
    while (parser.HandleNextDocument(handler)) {
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    std::printf("%ld events, %.2f s wall, %.2f s CPU\n", handler.events, wall, cpu);
    return 0;
}
