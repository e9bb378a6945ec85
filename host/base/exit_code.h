// Where a program's exceptions become its exit code, the one place each of raytrace,
// raytrace-bench, raytrace-accuracy and raytrace-kernel-variants has: InputError 2, anything
// else 1, each printed on stderr as "program: message".
#pragma once

#include "base/errors.h"

#include <iostream>
#include <new>
#include <string_view>

namespace rt {

template <class Run>
int exitCodeOf(std::string_view program, const Run& run) {
    try {
        return run();
    } catch (const InputError& error) {
        std::cerr << program << ": " << error.what() << '\n';
        return exitInputError;
    } catch (const std::bad_alloc&) {  // where the amount asked for is not known
        std::cerr << program << ": out of memory\n";
        return exitRuntimeError;
    } catch (const std::exception& error) {
        std::cerr << program << ": " << error.what() << '\n';
        return exitRuntimeError;
    }
}

}  // namespace rt
