/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOIL package for LAMMPS: SPH solid mechanics with tensile damage.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

// Words of the package's input that extend a yes/no keyword with a third value: the words
// LAMMPS's utils::logical accepts, in any case, so that the third value is checked first
// and a wrong word can be refused with an error that names all three.

#ifndef LMP_SPH_SOIL_INPUT_H
#define LMP_SPH_SOIL_INPUT_H

#include <cctype>
#include <string>

namespace LAMMPS_NS {
namespace SPHSoil {

  // 1 for yes/on/true/1, 0 for no/off/false/0 (any case), -1 for any other word
  inline int logical_word(std::string word)
  {
    for (auto &c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (word == "yes" || word == "on" || word == "true" || word == "1") return 1;
    if (word == "no" || word == "off" || word == "false" || word == "0") return 0;
    return -1;
  }

}    // namespace SPHSoil
}    // namespace LAMMPS_NS

#endif
