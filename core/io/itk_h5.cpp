// HDF5's C API on an in-memory file (the "core" driver): the bytes are read and written by
// uscal, so a write is atomic and a read never lets the library touch a partial file.
#include "core/io/itk_h5.h"

#include <hdf5.h>

#include <cstring>
#include <vector>

#include "core/io/itk_transform_types.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal {

namespace {

constexpr const char* kSceneDataset = "/uscal_slicer_scene";

// An HDF5 identifier closed when it goes out of scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// HDF5 prints its error stack to stderr by default; uscal reports one line instead.
void SilenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void Check(bool ok, const std::string& path, const std::string& what) {
  if (!ok) ThrowInputError(path, 0, what);
}

void WriteString(hid_t location, const char* name, const std::string& value,
                 const std::string& path) {
  const Handle type(H5Tcopy(H5T_C_S1), &H5Tclose);
  Check(type.ok() && H5Tset_size(type.get(), H5T_VARIABLE) >= 0, path,
        "cannot make an HDF5 string");
  const hsize_t one = 1;
  const Handle space(H5Screate_simple(1, &one, nullptr), &H5Sclose);
  const Handle set(
      H5Dcreate2(location, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      &H5Dclose);
  const char* data[1] = {value.c_str()};
  Check(set.ok() && H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0, path,
        std::string("cannot write the HDF5 dataset ") + name);
}

void WriteDoubles(hid_t location, const char* name, const std::vector<double>& values,
                  const std::string& path) {
  const hsize_t count = values.size();
  const Handle space(H5Screate_simple(1, &count, nullptr), &H5Sclose);
  const Handle set(H5Dcreate2(location, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                              H5P_DEFAULT),
                   &H5Dclose);
  Check(set.ok() && H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                             values.data()) >= 0,
        path, std::string("cannot write the HDF5 dataset ") + name);
}

// An open dataset with its type and dataspace.
struct Dataset {
  Dataset(hid_t file, const std::string& name)
      : set(H5Dopen2(file, name.c_str(), H5P_DEFAULT), &H5Dclose),
        type(set.ok() ? H5Dget_type(set.get()) : -1, &H5Tclose),
        space(set.ok() ? H5Dget_space(set.get()) : -1, &H5Sclose) {}
  bool ok() const { return type.ok() && space.ok(); }
  Handle set, type, space;
};

// nullopt when the dataset does not exist; throws when it is not one string.
std::optional<std::string> ReadString(hid_t file, const std::string& name,
                                      const std::string& path) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) return std::nullopt;
  const Dataset dataset(file, name);
  Check(dataset.ok() && H5Tget_class(dataset.type.get()) == H5T_STRING &&
            H5Sget_simple_extent_npoints(dataset.space.get()) == 1,
        path, name + ": expected one string");
  if (H5Tis_variable_str(dataset.type.get()) > 0) {
    const Handle memory(H5Tcopy(H5T_C_S1), &H5Tclose);
    H5Tset_size(memory.get(), H5T_VARIABLE);
    char* data[1] = {nullptr};
    Check(H5Dread(dataset.set.get(), memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0 &&
              data[0] != nullptr,
          path, name + ": cannot read the string");
    std::string value(data[0]);
    H5Dvlen_reclaim(memory.get(), dataset.space.get(), H5P_DEFAULT, data);
    return value;
  }
  const size_t size = H5Tget_size(dataset.type.get());
  Check(size > 0 && size < 4096, path, name + ": string of unexpected size");
  std::vector<char> buffer(size + 1, '\0');
  const Handle memory(H5Tcopy(H5T_C_S1), &H5Tclose);
  H5Tset_size(memory.get(), size + 1);
  Check(H5Dread(dataset.set.get(), memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) >= 0,
        path, name + ": cannot read the string");
  return std::string(buffer.data());
}

// Empty when the dataset does not exist.
std::vector<double> ReadDoubles(hid_t file, const std::string& name, const std::string& path) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) return {};
  const Dataset dataset(file, name);
  Check(dataset.ok() && H5Tget_class(dataset.type.get()) == H5T_FLOAT &&
            H5Sget_simple_extent_ndims(dataset.space.get()) == 1,
        path, name + ": expected a list of numbers");
  const hssize_t count = H5Sget_simple_extent_npoints(dataset.space.get());
  Check(count >= 0 && count <= 64, path,
        name + ": " + std::to_string(count) + " numbers (at most 64 read)");
  std::vector<double> values(static_cast<size_t>(count));
  Check(count == 0 || H5Dread(dataset.set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                              values.data()) >= 0,
        path, name + ": cannot read the numbers");
  return values;
}

std::string ReadFileBytes(const std::string& path) {
  if (CheckInputFile(path, InputKind::kBinary) > kMaxItkH5Bytes) {
    ThrowInputError(path, 0, "larger than 16 MiB: not a transform file");
  }
  return ReadInputFile(path, InputKind::kBinary);
}

}  // namespace

std::string ItkH5Bytes(const Matrix34& resampling, std::optional<SlicerScene> scene,
                       const std::string& path) {
  if (!resampling.allFinite()) ThrowInputError(path, 0, "the transform is not finite");
  SilenceHdf5();
  const Handle access(H5Pcreate(H5P_FILE_ACCESS), &H5Pclose);
  Check(access.ok() && H5Pset_fapl_core(access.get(), 1 << 16, 0) >= 0, path,
        "cannot set up an in-memory HDF5 file");
  std::vector<char> image;
  {
    const Handle file(H5Fcreate("uscal-transform.h5", H5F_ACC_TRUNC, H5P_DEFAULT, access.get()),
                      &H5Fclose);
    Check(file.ok(), path, "cannot create an in-memory HDF5 file");
    unsigned major = 0, minor = 0, release = 0;
    H5get_libversion(&major, &minor, &release);
    WriteString(file.get(), "/HDFVersion",
                "HDF5 library version: " + std::to_string(major) + "." + std::to_string(minor) +
                    "." + std::to_string(release),
                path);
    WriteString(file.get(), "/ITKVersion", "written by uscal (ITK transform format)", path);
    WriteString(file.get(), "/OSName", "Linux", path);
    WriteString(file.get(), "/OSVersion", "", path);
    if (scene) WriteString(file.get(), kSceneDataset, SlicerSceneName(*scene), path);
    const Handle group(
        H5Gcreate2(file.get(), "/TransformGroup", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
        &H5Gclose);
    const Handle first(
        H5Gcreate2(file.get(), "/TransformGroup/0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
        &H5Gclose);
    Check(group.ok() && first.ok(), path, "cannot create the HDF5 group /TransformGroup/0");
    std::vector<double> parameters;
    for (int i = 0; i < 9; ++i) parameters.push_back(resampling(i / 3, i % 3));
    for (int i = 0; i < 3; ++i) parameters.push_back(resampling(i, 3));
    WriteDoubles(first.get(), "TransformFixedParameters", {0, 0, 0}, path);
    WriteDoubles(first.get(), "TransformParameters", parameters, path);
    WriteString(first.get(), "TransformType", "AffineTransform_double_3_3", path);
    Check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL) >= 0, path, "cannot flush the HDF5 file");
    const ssize_t size = H5Fget_file_image(file.get(), nullptr, 0);
    Check(size > 0, path, "cannot get the HDF5 file image");
    image.resize(static_cast<size_t>(size));
    Check(H5Fget_file_image(file.get(), image.data(), image.size()) == size, path,
          "cannot get the HDF5 file image");
  }
  return std::string(image.data(), image.size());
}

ItkAffineFile ReadItkH5(const std::string& path) {
  const std::string bytes = ReadFileBytes(path);
  if (bytes.empty()) ThrowInputError(path, 0, "empty file");
  if (bytes.compare(0, 8, "\x89HDF\r\n\x1a\n") != 0) {
    ThrowInputError(path, 0, "not an HDF5 file (no HDF5 signature at its start)");
  }
  SilenceHdf5();
  const Handle access(H5Pcreate(H5P_FILE_ACCESS), &H5Pclose);
  Check(access.ok() && H5Pset_fapl_core(access.get(), 1 << 16, 0) >= 0 &&
            H5Pset_file_image(access.get(), const_cast<char*>(bytes.data()), bytes.size()) >= 0,
        path, "cannot set up an in-memory HDF5 file");
  const Handle file(H5Fopen("uscal-transform.h5", H5F_ACC_RDONLY, access.get()), &H5Fclose);
  Check(file.ok(), path, "not a readable HDF5 file (truncated or corrupt)");
  Check(H5Lexists(file.get(), "/TransformGroup", H5P_DEFAULT) > 0, path,
        "no /TransformGroup: not an ITK transform file");
  const Handle group(H5Gopen2(file.get(), "/TransformGroup", H5P_DEFAULT), &H5Gclose);
  H5G_info_t info{};
  Check(group.ok() && H5Gget_info(group.get(), &info) >= 0, path, "/TransformGroup: not a group");
  Check(info.nlinks <= 16, path,
        "/TransformGroup: " + std::to_string(info.nlinks) + " transforms (uscal reads one affine)");
  std::vector<ItkTransformRecord> records;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const std::string where = "/TransformGroup/" + std::to_string(i);
    const std::optional<std::string> type = ReadString(file.get(), where + "/TransformType", path);
    if (!type) ThrowInputError(path, 0, where + "/TransformType: missing");
    records.push_back({*type, 0, ReadDoubles(file.get(), where + "/TransformParameters", path),
                       ReadDoubles(file.get(), where + "/TransformFixedParameters", path), where});
  }
  ItkAffineFile result;
  result.resampling = SingleItkAffine(records, path);
  if (const std::optional<std::string> name = ReadString(file.get(), kSceneDataset, path)) {
    SlicerScene scene = SlicerScene::kPlus;
    if (!ParseSlicerScene(*name, &scene)) {
      ThrowInputError(path, 0,
                      std::string(kSceneDataset) + " '" + *name + "': expected plus or ras");
    }
    result.scene = scene;
  }
  return result;
}

}  // namespace uscal
