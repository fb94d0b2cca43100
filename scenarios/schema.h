// The input files' keys, declared once: the declarations (input/key_decl.h) of a scenario, of
// a campaign file and of an FDI replay configuration, section by section
// (schema_<section>.cpp). The loaders read through them (input::Node takes a key's range,
// default and choices from them and refuses to read a key that is not declared), and
// `rocketsim reference` (key_reference.h) and `rocketsim schema` (schema_json.h) are generated
// from them.
#pragma once

#include <string>

#include "input/key_decl.h"
#include "input/yaml_reader.h"

namespace rocketsim::scenarios {

using input::Schema;
using input::SchemaTable;

// The kinds of input file whose keys are declared.
enum class Document { Scenario, Campaign, Replay };

// The declarations of each kind of input file.
const Schema& DocumentSchema(Document d);

// Parses a whole document of one kind, to be read through its declarations (input::Node::Parse).
// `schema_path` is the declared path of the document's root ("" for a whole file;
// "imu.faults[]" for one fault given on its own).
input::Node ParseDocument(const std::string& text, const std::string& file,
                          Document d = Document::Scenario, const std::string& schema_path = "");

// The section tables (schema_<section>.cpp), each declaring its keys into `s`, in the order
// of the reference page.
void DeclareTopLevel(Schema* s);
void DeclareEnvironment(Schema* s);
void DeclareVehicle(Schema* s);
void DeclareAero(const input::SchemaTable& t);  // under vehicle.stages[].aero and .aero_increment
void DeclareGuidance(Schema* s);
void DeclareImu(Schema* s);
void DeclareOnboard(Schema* s);  // dispersions, navigation, onboard_model
void DeclareFdi(Schema* s);
void DeclareCampaign(Schema* s);

}  // namespace rocketsim::scenarios
