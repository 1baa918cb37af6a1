// Writes the hand-written baseline table (docs/design.md, "Baselines") as a Q-table YAML:
//   make_hand_table OUTPUT.yaml [PACKAGE_VERSION]
#include <iostream>

#include "wallfollow_rl/hand_table.hpp"
#include "wallfollow_rl/q_table_file.hpp"

int main(int argc, char** argv)
{
  if (argc < 2 || argc > 3)
  {
    std::cerr << "usage: make_hand_table OUTPUT.yaml [PACKAGE_VERSION]\n";
    return 2;
  }
  try
  {
    wallfollow_rl::saveQTable(argv[1], wallfollow_rl::handWrittenTable(argc == 3 ? argv[2] : ""));
  }
  catch (const std::exception& e)
  {
    std::cerr << "make_hand_table: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
