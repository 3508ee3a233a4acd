#include "core/output/xdmf_writer.hpp"

#include "core/output/atomic_file.hpp"
#include "core/output/xml_escape.hpp"
#include "core/output/h5_writer.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace spinflate::output {

std::string modal_xdmf_text(const std::string& h5_file_name, const MeshData& mesh, const ModalData& modal) {
  const bool vis = has_vis_data(mesh, modal);
  const std::string h5 = xml_escape(h5_file_name);
  const std::string points_path = vis ? "/mesh/vis_points" : "/mesh/nodes";
  const std::string cells_path = vis ? "/mesh/vis_quads" : "/mesh/quads";
  const std::string displacement_path = vis ? "/modal/vis_displacement" : "/modal/node_displacement";
  const long long points = vis ? mesh.vis_points.rows() : mesh.nodes.rows();
  const long long cells = vis ? mesh.vis_quads.rows() : mesh.quads.rows();
  const long long modes = modal.frequency_hz.size();

  std::ostringstream x;
  x << std::setprecision(12);
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"modes\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (long long k = 0; k < modes; ++k) {
    const double f = modal.frequency_hz[k];
    const std::string label = k < static_cast<long long>(modal.label.size()) ? modal.label[k] : "";
    x << "      <Grid Name=\"mode_" << k + 1 << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << k + 1 << "\" />\n"
      << "        <Information Name=\"frequency_hz\" Value=\"" << f << "\" />\n"
      << "        <Information Name=\"label\" Value=\"" << xml_escape(label) << "\" />\n"
      << "        <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << cells << "\">\n"
      << "          <DataItem Dimensions=\"" << cells << " 4\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">"
      << h5 << ":" << cells_path << "</DataItem>\n"
      << "        </Topology>\n"
      << "        <Geometry GeometryType=\"XYZ\">\n"
      << "          <DataItem Dimensions=\"" << points << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
      << h5 << ":" << points_path << "</DataItem>\n"
      << "        </Geometry>\n"
      // The HyperSlab's first item is [start; stride; count] per dimension of the 3-D
      // [modes, points, 3] dataset: it picks the slab of mode k.
      << "        <Attribute Name=\"mode_shape\" AttributeType=\"Vector\" Center=\"Node\">\n"
      << "          <DataItem ItemType=\"HyperSlab\" Dimensions=\"1 " << points << " 3\" Type=\"HyperSlab\">\n"
      << "            <DataItem Dimensions=\"3 3\" Format=\"XML\">" << k << " 0 0 1 1 1 1 " << points
      << " 3</DataItem>\n"
      << "            <DataItem Dimensions=\"" << modes << " " << points
      << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":" << displacement_path
      << "</DataItem>\n"
      << "          </DataItem>\n"
      << "        </Attribute>\n"
      << "        <Attribute Name=\"frequency_hz\" AttributeType=\"Scalar\" Center=\"Grid\">\n"
      << "          <DataItem Dimensions=\"1\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" << f
      << "</DataItem>\n"
      << "        </Attribute>\n"
      << "      </Grid>\n";
  }
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

void write_modal_xdmf(const std::string& xmf_path, const std::string& h5_file_name_relative, const MeshData& mesh,
                      const ModalData& modal) {
  check_consistent(mesh, modal);
  const std::string text = modal_xdmf_text(h5_file_name_relative, mesh, modal);
  write_text_atomically(xmf_path, text);
}

}  // namespace spinflate::output
