#pragma once
// A minimal streaming JSON writer for the CLI's --json output. Numbers are written in the
// shortest form that reads back to the same double; non-finite numbers become null.

#include <string>
#include <string_view>
#include <vector>

namespace mf::cli {

class JsonWriter {
public:
    JsonWriter& beginObject();
    JsonWriter& endObject();
    JsonWriter& beginArray();
    JsonWriter& endArray();
    JsonWriter& key(std::string_view name);
    JsonWriter& value(double number);
    JsonWriter& value(int number) { return value(static_cast<long long>(number)); }
    JsonWriter& value(long long number);
    JsonWriter& value(std::string_view text);
    JsonWriter& value(const char* text) { return value(std::string_view(text)); }
    JsonWriter& value(bool flag);

    const std::string& str() const { return out_; }

private:
    void separate();
    std::string out_;
    std::vector<bool> firstInScope_;
    bool afterKey_ = false;
};

}  // namespace mf::cli
