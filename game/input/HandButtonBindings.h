#pragma once
// HandButtonBindings: what a hand-shape change does in the game. An open hand closing into a fist
// is a press, a fist opening is a release (the paper's "stone" and "paper" used as buttons).
// Plain data, loaded from the "hand_buttons" section of the controls file (InputConfig.h).

#include <optional>
#include <string_view>

namespace hd {

/// A game action a gesture (or a key) can trigger.
enum class GameAction { None, Reset, Camera, Pause };

/// "none", "reset", "camera", "pause".
std::string_view toString(GameAction action);
std::optional<GameAction> parseGameAction(std::string_view name);

struct HandButtonBindings {
    /// The right hand grips the wheel as a fist while steering, so its shape changes are not bound
    /// by default; the free left hand's fist changes the camera.
    GameAction rightFist = GameAction::None;  ///< right hand closes (press)
    GameAction rightOpen = GameAction::None;  ///< right hand opens (release)
    GameAction leftFist = GameAction::Camera; ///< left hand closes (press)
    GameAction leftOpen = GameAction::None;   ///< left hand opens (release)
};

}  // namespace hd
