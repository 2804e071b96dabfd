// libFuzzer target: both face model readers on arbitrary bytes. Beyond "no crash, no leak, no
// unbounded allocation" (ASan/UBSan, -rss_limit_mb), every input that reads as a model must write
// canonically: format, read, format gives the same bytes.

#include "core/io/zcm.h"
#include "core/io/zsm.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace {

template <class Parse, class Format>
void checkRoundTrip(std::string_view text, Parse parse, Format format, const char* name) {
    auto model = parse(text, name);
    if (!model) return;
    auto first = format(*model);
    if (!first) std::abort();  // a model the reader accepted must be writable
    auto again = parse(*first, name);
    if (!again) std::abort();
    auto second = format(*again);
    if (!second || *second != *first) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    checkRoundTrip(text, mf::parseZcm, mf::formatZcm, "fuzz.zcm");
    checkRoundTrip(text, mf::parseZsm, mf::formatZsm, "fuzz.zsm");
    return 0;
}
