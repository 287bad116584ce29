#include "parkbot/perception/image_file.hpp"

#include "parkbot/core/error.hpp"

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace parkbot::perception {

namespace {

/// Position of the last two-byte marker FF code, or npos. In a JPEG's entropy-coded data a 0xFF
/// byte is always followed by 0x00 or a restart marker, so SOS (FF DA) and EOI (FF D9) are real.
std::size_t lastMarker(const std::vector<unsigned char>& b, unsigned char code)
{
    for (std::size_t i = b.size(); i >= 2; --i)
        if (b[i - 2] == 0xFF && b[i - 1] == code)
            return i - 2;
    return std::string::npos;
}

bool isTruncatedJpeg(const std::vector<unsigned char>& b)
{
    if (b.size() < 4 || b[0] != 0xFF || b[1] != 0xD8)
        return false; // not a JPEG
    const std::size_t sos = lastMarker(b, 0xDA), eoi = lastMarker(b, 0xD9);
    return sos == std::string::npos || eoi == std::string::npos || eoi < sos;
}

} // namespace

cv::Mat readImageFile(const std::string& path)
{
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw Error(path + ": no such image file");
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(path + ": not a regular file (a folder?), so not an image");
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.eof() && in.fail())
        throw Error(path + ": cannot be read");
    if (bytes.empty())
        throw Error(path + ": the file is empty, not an image");
    if (isTruncatedJpeg(bytes))
        throw Error(path + ": truncated JPEG (no end-of-image marker after its last scan)");
    cv::Mat image;
    try {
        // imdecode logs its own warning for an undecodable file; the one-line error says it.
        const auto previous = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
        try {
            image = cv::imdecode(bytes, cv::IMREAD_COLOR);
        } catch (...) {
            cv::utils::logging::setLogLevel(previous);
            throw;
        }
        cv::utils::logging::setLogLevel(previous);
    } catch (const cv::Exception& e) {
        // OpenCV refuses headers that claim more than CV_IO_MAX_IMAGE_PIXELS (2^30) pixels.
        throw Error(path + ": cannot decode the image: " + (e.err.empty() ? std::string(e.what()) : e.err));
    }
    if (image.empty())
        throw Error(path + ": cannot read as an image (not a JPEG, PNG or other format OpenCV decodes)");
    return image;
}

} // namespace parkbot::perception
