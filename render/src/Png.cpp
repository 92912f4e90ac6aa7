#include "spinscape/render/Png.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>
#include <stdexcept>
#include <system_error>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/AtomicFile.h"

namespace spinscape::render {

std::string encodePng(const Image& image) {
    if (image.empty() || image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4)
        throw std::invalid_argument("encodePng: empty or inconsistent image");
    vtkNew<vtkImageData> data;
    data->SetDimensions(image.width, image.height, 1);
    data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    auto* dst = static_cast<std::uint8_t*>(data->GetScalarPointer());
    const size_t row = static_cast<size_t>(image.width) * 4;
    for (int y = 0; y < image.height; ++y)  // VTK images start at the bottom row
        std::memcpy(dst + static_cast<size_t>(image.height - 1 - y) * row,
                    image.rgba.data() + static_cast<size_t>(y) * row, row);
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(data);
    writer->WriteToMemoryOn();
    writer->Write();
    vtkUnsignedCharArray* bytes = writer->GetResult();
    if (!bytes || bytes->GetNumberOfTuples() == 0) throw std::runtime_error("PNG encoding failed");
    return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                       static_cast<size_t>(bytes->GetNumberOfTuples() * bytes->GetNumberOfComponents()));
}

void writePng(const Image& image, const std::filesystem::path& path) {
    const std::string bytes = encodePng(image);  // encode first: nothing touches disk on failure
    core::writeFileAtomically(path, bytes);
}

Image readPng(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw core::InputError(path.string() + ": no such PNG file");
    vtkNew<vtkPNGReader> reader;
    if (!reader->CanReadFile(path.string().c_str()))
        throw core::InputError(path.string() + ": not a readable PNG file");
    reader->SetFileName(path.string().c_str());
    reader->Update();
    vtkImageData* data = reader->GetOutput();
    int dims[3] = {0, 0, 0};
    data->GetDimensions(dims);
    vtkDataArray* scalars = data->GetPointData()->GetScalars();
    if (!scalars || dims[0] < 1 || dims[1] < 1 || data->GetScalarType() != VTK_UNSIGNED_CHAR)
        throw core::InputError(path.string() + ": unsupported PNG (need 8-bit samples)");
    const int channels = data->GetNumberOfScalarComponents();
    const auto* src = static_cast<const std::uint8_t*>(data->GetScalarPointer());
    Image image(dims[0], dims[1]);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* s =
                src + (static_cast<size_t>(image.height - 1 - y) * image.width + x) * channels;
            std::uint8_t* d = image.pixel(x, y);
            const bool grey = channels < 3;
            d[0] = s[0];
            d[1] = grey ? s[0] : s[1];
            d[2] = grey ? s[0] : s[2];
            d[3] = channels == 2 ? s[1] : channels == 4 ? s[3] : 255;
        }
    }
    return image;
}

}  // namespace spinscape::render
