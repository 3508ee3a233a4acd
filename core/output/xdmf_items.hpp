// Pieces of the XDMF 3 files (modal, sweep shapes, transient), written the one way that both of
// ParaView's readers take: the Xdmf3 readers (vtkXdmf3Reader, ParaView's default for .xmf) skip
// HyperSlab and Function data items ("Skipping unrecognized array type"), so every array is a
// whole HDF5 dataset or inline XML; the legacy XDMF reader (vtkXdmfReader) reads those too.
// Grid-centred attributes become VTK field data in both readers: the per-grid numbers (mode
// number, frequency, time, spin) and the label as its character codes (UChar: VTK has no string
// field data from XDMF; docs/visualization.md shows how to print it).
#pragma once

#include <sstream>
#include <string>

#include "core/output/xml_escape.hpp"

namespace spinflate::output::xdmf {

inline const char* header() {
  return "<?xml version=\"1.0\" ?>\n"
         "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
         "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
         "  <Domain>\n";
}
inline const char* footer() { return "  </Domain>\n</Xdmf>\n"; }

/// A whole HDF5 dataset `h5:path` of `rows` × `cols` (cols 0: one-dimensional).
inline std::string hdf(const std::string& h5, const std::string& path, long long rows, long long cols, bool integer,
                       int precision) {
  std::ostringstream x;
  x << "<DataItem Dimensions=\"" << rows;
  if (cols > 0) x << " " << cols;
  x << "\" NumberType=\"" << (integer ? "Int" : "Float") << "\" Precision=\"" << precision << "\" Format=\"HDF\">"
    << xml_escape(h5) << ":" << path << "</DataItem>";
  return x.str();
}

/// A quadrilateral surface: cells from h5:cells_path ([cells, 4] i32), points from
/// h5:points_path ([points, 3], f64 when `precision` is 8, f32 when 4).
inline std::string surface(const std::string& h5, const std::string& cells_path, long long cells,
                           const std::string& points_path, long long points, int precision, const char* indent) {
  std::ostringstream x;
  x << indent << "<Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << cells << "\">\n"
    << indent << "  " << hdf(h5, cells_path, cells, 4, true, 4) << "\n"
    << indent << "</Topology>\n"
    << indent << "<Geometry GeometryType=\"XYZ\">\n"
    << indent << "  " << hdf(h5, points_path, points, 3, false, precision) << "\n"
    << indent << "</Geometry>\n";
  return x.str();
}

/// A node-centred vector read from h5:path ([points, 3]).
inline std::string node_vector(const std::string& name, const std::string& h5, const std::string& path, long long points,
                               int precision, const char* indent) {
  std::ostringstream x;
  x << indent << "<Attribute Name=\"" << name << "\" AttributeType=\"Vector\" Center=\"Node\">\n"
    << indent << "  " << hdf(h5, path, points, 3, false, precision) << "\n"
    << indent << "</Attribute>\n";
  return x.str();
}

/// A grid-centred number (VTK field data with one tuple).
inline std::string field_number(const std::string& name, double value, const char* indent) {
  std::ostringstream x;
  x.precision(17);
  x << indent << "<Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Grid\">\n"
    << indent << "  <DataItem Dimensions=\"1\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" << value
    << "</DataItem>\n"
    << indent << "</Attribute>\n";
  return x.str();
}

/// A grid-centred text as its character codes (VTK field data: an unsigned char array);
/// nothing for an empty text (a zero-length item is not valid XDMF).
inline std::string field_text(const std::string& name, const std::string& text, const char* indent) {
  if (text.empty()) return "";
  std::ostringstream x;
  x << indent << "<Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Grid\">\n"
    << indent << "  <DataItem Dimensions=\"" << text.size() << "\" NumberType=\"UChar\" Precision=\"1\" Format=\"XML\">";
  for (size_t i = 0; i < text.size(); ++i) x << (i ? " " : "") << static_cast<int>(static_cast<unsigned char>(text[i]));
  x << "</DataItem>\n" << indent << "</Attribute>\n";
  return x.str();
}

}  // namespace spinflate::output::xdmf
