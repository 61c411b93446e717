// urdfdom's reading of a robot description, with its complaints turned into located kingen errors.
#pragma once

#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>

namespace kingen::urdf {

// urdf::parseURDF of `text`, whose TinyXML document is `document`. urdfdom logs why it rejects a file through
// console_bridge; that message is captured (nothing is printed) and thrown as a kingen::Error at the element of
// the link or joint it names, or at the file when it names none.
::urdf::ModelInterfaceSharedPtr urdfdom_model(const std::string& text, const TiXmlDocument& document,
                                              const std::string& file);

}  // namespace kingen::urdf
