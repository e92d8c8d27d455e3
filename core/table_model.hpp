#pragma once
// The half of a core::Model that a ParameterTable answers, written once: a model over one input
// struct (the head impact's spec, the seat pan case, the sled setup) whose keys a table declares
// keeps a base input, and its parameters, their declarations, its base values and the input at a
// point all come from the table. A model derives from TableModel<Input, Spec>, checks a whole
// input in make_spec (which makes the Spec a run takes: the input itself, validated, unless the
// model's runs take another type), and adds its responses and its run.
//
//   class SeatStructureModel : public core::TableModel<SeatPanCase> {
//       SeatStructureModel(SeatPanCase base, std::string label)
//           : TableModel("seat_structure", seat_pan_parameters(), std::move(base), std::move(label)) {}
//       ...
//   };
#include <string>
#include <utility>
#include <vector>

#include "core/model.hpp"
#include "core/parameter_table.hpp"

namespace crushpad::core {

template <class Input, class Spec = Input>
class TableModel : public Model {
public:
    std::string kind() const override { return kind_; }
    std::string label() const override { return label_; }
    /// The table's numeric keys for the base input, group items expanded ("padding.layers[2].E").
    std::vector<std::pair<std::string, ParameterInfo>> parameters() const override {
        std::vector<std::pair<std::string, ParameterInfo>> out;
        for (const std::string& key : table_->numeric_keys(base_)) out.emplace_back(key, table_->info(key));
        return out;
    }
    /// The table's declaration of the key; an item key must name an item the base has
    /// ("padding.layers[3].E" of a two-layer model is not one).
    ParameterInfo parameter(const std::string& key) const override {
        const ParameterInfo& info = table_->info(key);
        const KeyPath p = split_key(key);
        if (p.item > 0 && p.item > table_->items(base_, p.group))
            throw ParameterError(key, "the model " + label_ + " has " + std::to_string(table_->items(base_, p.group)) +
                                          " [[" + p.group + "]] section(s)");
        return info;
    }
    double base_value(const std::string& key) const override { return table_->number(base_, key); }
    /// spec_at(point), for its ParameterError.
    void check(const ParameterPoint& point) const override { spec_at(point); }

    const Input& base() const { return base_; }
    /// The base input with the point's values set, each checked where it is set (ParameterError
    /// naming the key); the whole is checked by spec_at.
    virtual Input input_at(const ParameterPoint& point) const {
        Input in = base_;
        for (const auto& [key, value] : point.numbers) table_->set(in, key, value);
        for (const auto& [key, choice] : point.choices) table_->set(in, key, choice);
        return in;
    }
    /// input_at(point) checked whole: what a run at the point takes. ParameterError for a bad point.
    Spec spec_at(const ParameterPoint& point) const { return make_spec(input_at(point)); }

protected:
    /// `table` must outlive the model (the models' tables are static). The derived model checks
    /// `base` in its own constructor (make_spec is not yet its own here).
    TableModel(std::string kind, const ParameterTable<Input>& table, Input base, std::string label)
        : kind_(std::move(kind)), table_(&table), base_(std::move(base)), label_(std::move(label)) {}

    /// Checks what the table's setters cannot check of a whole input (combinations of keys) and
    /// makes the spec a run takes; ParameterError for a bad input.
    virtual Spec make_spec(Input input) const = 0;

    const ParameterTable<Input>& table() const { return *table_; }

private:
    std::string kind_;
    const ParameterTable<Input>* table_;
    Input base_;
    std::string label_;
};

}  // namespace crushpad::core
