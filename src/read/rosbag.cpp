// rosbag: ROS 1 bags of openni_tracker's tf stream. The format (detection by the bag's first
// line, which needs no library) is here; the reader, which needs librosbag, is the module
// obc-rosbag.so, loaded the first time a bag is opened (rosbag_reader.hpp).
#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "obc/error.hpp"
#include "obc/numbers.hpp"
#include "rosbag_reader.hpp"

// Defined only where the reader's object is linked in (test and fuzz executables).
extern "C" [[gnu::weak]] const obc::dataset::BagReaderEntry* obc_rosbag_reader();

namespace obc::dataset {

namespace {

/// The folder of the running executable (/proc/self/exe, symbolic links resolved).
std::string executableFolder() {
    std::vector<char> buf(4096);
    for (;;) {
        const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size());
        if (n < 0)
            throw Error(ExitCode::unavailable, std::string("cannot find the ROS bag reader ") +
                                                   kBagReaderFile + ": /proc/self/exe: " +
                                                   std::strerror(errno));
        if (static_cast<std::size_t>(n) < buf.size()) {
            const std::string exe(buf.data(), static_cast<std::size_t>(n));
            const std::size_t slash = exe.rfind('/');
            return slash == std::string::npos || slash == 0 ? std::string("/") : exe.substr(0, slash);
        }
        buf.resize(buf.size() * 2);
    }
}

/// dlerror()'s text, which names `path` first (else it is put first).
std::string dlErrorAt(const std::string& path) {
    const char* e = ::dlerror();
    const std::string why = e ? e : "unknown error";
    return why.rfind(path + ":", 0) == 0 ? why : path + ": " + why;
}

/// Loads the module: beside the executable, else in ../lib/obc/ beside an installed bin/obc.
/// A module that exists but does not load, or belongs to another build, is an error at once.
const BagReaderEntry* loadBagReader() {
    const std::string dir = executableFolder();
    const std::size_t up = dir.rfind('/');
    const std::string prefix = up == std::string::npos || up == 0 ? std::string() : dir.substr(0, up);
    const std::string candidates[] = {dir + "/" + kBagReaderFile,
                                      prefix + "/lib/obc/" + kBagReaderFile};
    auto fail = [](const std::string& why) {
        return Error(ExitCode::unavailable,
                     "cannot load the ROS bag reader: " + why + " (the reader of bags is the module " +
                         kBagReaderFile + ", built and installed with obc)");
    };
    std::string missing;
    for (const std::string& path : candidates) {
        void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const std::string why = dlErrorAt(path);
            if (::access(path.c_str(), F_OK) == 0) throw fail(why);
            missing += (missing.empty() ? "" : "; ") + why;
            continue;
        }
        using EntryFn = const BagReaderEntry* (*)();
        auto entry_fn = reinterpret_cast<EntryFn>(::dlsym(handle, kBagReaderEntryName));
        if (!entry_fn) throw fail(dlErrorAt(path));
        const BagReaderEntry* entry = entry_fn();
        if (!entry || !entry->build || !entry->open || std::strcmp(entry->build, kBagReaderBuild) != 0)
            throw fail(path + ": it was built for " +
                       (entry && entry->build ? quoteForMessage(entry->build) : std::string("another obc")) +
                       ", this obc is " + quoteForMessage(kBagReaderBuild));
        return entry;  // the module stays loaded until the process ends
    }
    throw fail(missing);
}

/// The reader's entry: linked in, or loaded once (a failed load is tried again at the next bag).
const BagReaderEntry& bagReader() {
    if (obc_rosbag_reader) return *obc_rosbag_reader();
    static const BagReaderEntry* const loaded = loadBagReader();
    return *loaded;
}

bool sniff(std::string_view head) { return head.substr(0, 13) == "#ROSBAG V2.0\n"; }

}  // namespace

FormatSpec rosbagFormat() {
    return FormatSpec{"rosbag", "ROS 1 bag of openni_tracker's tf2_msgs/TFMessage (--topic, default /tf)",
                      {"bag"}, sniff,
                      [](InputFile& in, const ReaderOptions& o) { return bagReader().open(in, o); }};
}

}  // namespace obc::dataset
