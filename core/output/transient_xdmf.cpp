#include "core/output/transient_xdmf.hpp"

#include "core/output/atomic_file.hpp"
#include "core/output/xml_escape.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace spinflate::output {
namespace {

void check_inputs(const MeshData& mesh, const std::vector<double>& times) {
  if (mesh.nodes.rows() < 1 || mesh.quads.rows() < 1)
    throw std::invalid_argument("write_transient_xdmf: the mesh has no nodes or no quads");
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1]))) {
      throw std::invalid_argument("write_transient_xdmf: times must be finite and strictly increasing (frame " +
                                  std::to_string(k) + ")");
    }
  }
}

}  // namespace

std::string transient_xdmf_text(const std::string& h5_file_name, const MeshData& mesh,
                                const std::vector<double>& times) {
  const std::string h5 = xml_escape(h5_file_name);
  const long long nodes = mesh.nodes.rows();
  const long long cells = mesh.quads.rows();
  const long long steps = static_cast<long long>(times.size());
  const std::string positions = std::to_string(steps) + " " + std::to_string(nodes) + " 3";

  std::ostringstream x;
  x.precision(17);  // times exactly as stored
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"transient\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (long long k = 0; k < steps; ++k) {
    // [start; stride; count] per dimension of the [steps, nodes, 3] positions: frame k.
    std::ostringstream slab;
    slab << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"1 " << nodes << " 3\" Type=\"HyperSlab\">\n"
         << "              <DataItem Dimensions=\"3 3\" Format=\"XML\">" << k << " 0 0 1 1 1 1 " << nodes
         << " 3</DataItem>\n"
         << "              <DataItem Dimensions=\"" << positions
         << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/transient/node_position</DataItem>\n"
         << "            </DataItem>";
    x << "      <Grid Name=\"frame_" << k << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << times[static_cast<size_t>(k)] << "\" />\n"
      << "        <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << cells << "\">\n"
      << "          <DataItem Dimensions=\"" << cells << " 4\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">"
      << h5 << ":/mesh/quads</DataItem>\n"
      << "        </Topology>\n"
      << "        <Geometry GeometryType=\"XYZ\">\n"
      << "          " << slab.str() << "\n"
      << "        </Geometry>\n"
      << "        <Attribute Name=\"displacement\" AttributeType=\"Vector\" Center=\"Node\">\n"
      << "          <DataItem ItemType=\"Function\" Function=\"$0 - $1\" Dimensions=\"" << nodes << " 3\">\n"
      << "            " << slab.str() << "\n"
      << "            <DataItem Dimensions=\"" << nodes << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
      << h5 << ":/mesh/nodes</DataItem>\n"
      << "          </DataItem>\n"
      << "        </Attribute>\n";
    for (const char* name : {"spin_rate_rad_s", "pressure_pa", "wrinkle_indicator"}) {
      x << "        <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Grid\">\n"
        << "          <DataItem ItemType=\"HyperSlab\" Dimensions=\"1\" Type=\"HyperSlab\">\n"
        << "            <DataItem Dimensions=\"3 1\" Format=\"XML\">" << k << " 1 1</DataItem>\n"
        << "            <DataItem Dimensions=\"" << steps << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
        << h5 << ":/transient/" << name << "</DataItem>\n"
        << "          </DataItem>\n"
        << "        </Attribute>\n";
    }
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

void write_transient_xdmf(const std::string& xmf_path, const std::string& h5_name, const MeshData& mesh,
                          const std::vector<double>& times) {
  check_inputs(mesh, times);
  const std::string text = transient_xdmf_text(h5_name, mesh, times);
  write_text_atomically(xmf_path, text);
}

}  // namespace spinflate::output
