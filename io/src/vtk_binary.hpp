// Decoding of VTK XML binary data arrays: inline base64 (format="binary") and
// appended data (raw or base64), each optionally compressed block by block by
// vtkZLibDataCompressor, with UInt32 or UInt64 headers. Written by hand: VTK
// itself is a heavy dependency for reading a few arrays, and every size read
// from the file must be checked before it is trusted.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace cvtmesh::vtk {

/// Why an array could not be decoded (the caller says where).
struct DecodeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Encoding {
  bool header64 = false;     ///< header_type="UInt64" (else UInt32)
  bool compressed = false;   ///< compressor="vtkZLibDataCompressor"
  bool big_endian = false;   ///< byte_order="BigEndian"
};

/// The bytes of one array. raw: the appended bytes from the array's offset to
/// the end of the data; base64: the text from the array's first character.
/// Throws DecodeError with the reason.
std::string decode_raw(const char* data, std::size_t size, const Encoding& e);
std::string decode_base64(const char* text, std::size_t size, const Encoding& e);

/// Bytes of a VTK scalar type ("Float64", "Int32", ...) as doubles; throws DecodeError on
/// an unknown type or a byte count that is not a multiple of the type's size.
std::vector<double> to_numbers(const std::string& bytes, const std::string& type, const Encoding& e);

/// Whether compressed arrays can be read (cvtmesh built with zlib).
bool inflate_available();

}  // namespace cvtmesh::vtk
