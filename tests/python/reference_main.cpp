// python_reference DIR: writes the reference results of every chain (reference_writer.hpp) into DIR/<module>/.
#include "reference_writer.hpp"

#include <exception>
#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: python_reference DIR\n";
        return 2;
    }
    try {
        for (const auto& [module, write] : kingen::python_tests::writers()) {
            const std::string dir = std::string(argv[1]) + "/" + module;
            std::filesystem::create_directories(dir);
            write(dir);
        }
    } catch (const std::exception& e) {
        std::cerr << "python_reference: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
