// Who may publish and subscribe what, derived from the wiring: each component instance its
// own output topics (plus its health and signals) and exactly the topics its inputs read; a
// relay its channels' both ends; the monitor and the soak's live view read only. The DDS
// Security permissions documents are made from this (tether security init), and every
// participant's grant is checked against it before anything starts.
#pragma once

#include <string>
#include <vector>

#include "runtime/config/deployment.h"
#include "runtime/security/keystore.h"

namespace tether::dds {

// The observers that are not component instances: read-only participants.
constexpr const char* kMonitorParticipant = "monitor";
constexpr const char* kSoakParticipant = "soak";

std::vector<security::ParticipantAccess> participant_access(const runtime::Deployment& d);

// The deployment's component instances, by name: the participants `run` starts.
std::vector<std::string> instance_names(const runtime::Deployment& d);

// With `dds.security` set, refuses before anything starts a keystore that cannot run these
// participants of the deployment: a missing, unreadable, expired or mismatched file, a
// document not signed by its CA, a grant that is not exactly the participant's wiring or
// not for the domain. Throws security::SecurityError naming the file and the participant.
// Without `dds.security`, does nothing.
void check_security(const runtime::Deployment& d, const std::vector<std::string>& participants);

// The Fast DDS participant properties of `participant` (its keystore files), or none when
// `dds.security` is not set.
security::Properties security_properties(const runtime::Deployment& d,
                                         const std::string& participant);

}  // namespace tether::dds
