// XML PolyData output shared by the particle and free-surface writers.
#include "io/polyDataFile.hpp"

#include "io/atomicFile.hpp"

#include "core/error.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace sph::io {

namespace {

// VTK reports errors through its output window; an observer keeps the first one instead,
// reduced to one line: "ERROR: In <source>, line N\n<class> (0x...): <message>\n\n".
void collectError(vtkObject*, unsigned long, void* clientData, void* callData)
{
    auto& first = *static_cast<std::string*>(clientData);
    if (callData == nullptr || !first.empty()) return;
    std::string text = static_cast<const char*>(callData);
    text.erase(text.find_last_not_of("\n ") + 1);
    text.erase(0, text.find_last_of('\n') + 1);
    if (const auto colon = text.find("): "); colon != std::string::npos) text.erase(0, colon + 3);
    first = text.empty() ? "unknown VTK error" : text;
}

// A full disk (ENOSPC, EDQUOT) or a file-size limit (EFBIG) in the words of the system: VTK
// reports these only as an error code, with a message about its pipeline.
bool outOfSpace(int error) { return error == ENOSPC || error == EDQUOT || error == EFBIG; }

} // namespace

void writePolyData(const std::filesystem::path& file, vtkPolyData* poly)
{
    const std::string name = file.string();
    writeAtomically(file, [&](const std::filesystem::path& tmp) {
        std::string message;
        vtkNew<vtkCallbackCommand> onError;
        onError->SetCallback(collectError);
        onError->SetClientData(&message);
        vtkNew<vtkXMLPolyDataWriter> writer;
        writer->AddObserver(vtkCommand::ErrorEvent, onError);
        writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, onError);
        writer->SetInputData(poly);
        writer->SetFileName(tmp.string().c_str());
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff(); // raw binary, not base64
        writer->SetCompressorTypeToZLib();
        writer->SetHeaderTypeToUInt64(); // block sizes beyond 4 GiB
        errno = 0;
        const int written = writer->Write();
        const int error = errno;
        if (outOfSpace(error) || writer->GetErrorCode() == vtkErrorCode::OutOfDiskSpaceError)
            message = outOfSpace(error) ? std::strerror(error) : "out of disk space";
        if (written != 1 || !message.empty())
            throw Error(name + ": cannot write VTK file " + tmp.string() + (message.empty() ? "" : ": " + message));
    });
}

void addTimeValue(vtkPolyData* poly, double time)
{
    vtkNew<vtkDoubleArray> timeValue;
    timeValue->SetName("TimeValue");
    timeValue->SetNumberOfTuples(1);
    timeValue->SetValue(0, time);
    poly->GetFieldData()->AddArray(timeValue);
}

} // namespace sph::io
