/**
 * \file human_template.h
 * \brief The MakeHuman training template: a traced decimation of the rest body, with body
 * parts from the skin weights and the left-right symmetry map.
 */
#pragma once

#include <pcl_sgsoft/field/template_parts.h>
#include <pcl_sgsoft/synth/human_generator.h>

#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief The 16 body parts (left and right apart) and which part mirrors which. */
struct BodyPartScheme
{
  std::vector<std::string> names;
  std::vector<int> mirror;
};
const BodyPartScheme&
bodyPartScheme ();

/** \brief The body part a bone belongs to (index into bodyPartScheme().names). */
int
bodyPartOfBone (const std::string& bone);

/** \brief Part of every body vertex: that of the bone with the largest skin weight. */
std::vector<int>
skinningPartLabels (const MakeHumanAssets& assets);

/** \brief Each vertex's mirror image across the x = 0 plane: the vertex nearest to (-x, y, z). */
std::vector<int>
mirrorSymmetry (const Surface& surface);

/** \brief The template and how it relates to the full-resolution body. */
struct HumanTemplate
{
  Surface surface;                   ///< the rest body, decimated (MakeHuman units)
  std::vector<int> body_vertex;      ///< template vertex -> full body vertex it stands for
  std::vector<int> template_of_body; ///< full body vertex -> nearest template vertex (by tracing)
  std::vector<int> symmetry;         ///< template vertex -> its mirror template vertex
  TemplateParts parts;               ///< skinning parts per template vertex
};

/** \brief Builds the template from the average body at rest, decimated to about \a vertices. */
HumanTemplate
buildHumanTemplate (const HumanGenerator& generator, int vertices);

/** \brief Writes template.off, template.body (body vertex per line), template.parts (part per
 * line), template.sym (mirror vertex per line) and template.lookup (template vertex per body vertex). */
void
saveHumanTemplate (const std::string& directory, const HumanTemplate& t);

/** \brief Reads what saveHumanTemplate() wrote. \throws std::runtime_error naming a missing or inconsistent file. */
HumanTemplate
loadHumanTemplate (const std::string& directory);

} // namespace sgsoft
} // namespace pcl
