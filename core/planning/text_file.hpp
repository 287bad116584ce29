#pragma once
// Internal: writing an output file of the planner atomically (temporary file + rename), so
// a failed write never leaves half a plan where a good one was.

#include "parkbot/core/error.hpp"

#include <cstdio>
#include <fstream>
#include <string>

namespace parkbot::planning::detail {

inline void writeTextFileAtomically(const std::string& path, const std::string& text)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw Error(path + ": cannot write (temporary file " + tmp + " cannot be created)");
        out << text;
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw Error(path + ": write failed");
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw Error(path + ": cannot replace the file");
    }
}

} // namespace parkbot::planning::detail
