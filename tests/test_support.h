#pragma once
// Helpers shared by the unit tests: random rotations with fixed seeds, CSV reading,
// and comparisons of rotations up to sign.

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "rotation/quaternion.h"

namespace flypath::test {

/// A uniformly distributed random rotation (Shoemake's subgroup algorithm).
inline Quat randomRotation(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double u1 = u(rng), u2 = u(rng), u3 = u(rng);
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    return Quat(a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3),
                b * std::cos(2 * kPi * u3));
}

/// The rotation angle between a and b in degrees (0 when they are the same rotation,
/// whatever their signs).
inline double rotationDistanceDegrees(const Quat& a, const Quat& b) {
    return degrees(angleBetween(a, b));
}

/// Rows of a CSV file with a header line; each row's fields as strings.
inline std::vector<std::vector<std::string>> readCsv(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        if (line.empty())
            continue;
        std::vector<std::string> fields;
        std::stringstream ss(line);
        std::string field;
        while (std::getline(ss, field, ','))
            fields.push_back(field);
        rows.push_back(fields);
    }
    return rows;
}

}  // namespace flypath::test
