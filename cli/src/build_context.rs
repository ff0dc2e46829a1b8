//! The session as the registry's factories see it.

use crate::commands::material::{material_by_tag, section_by_tag};
use crate::error::CliError;
use crate::session::Session;
use seisfe::kernel::{EleTag, NodeTag, Section, UniaxialMaterial};
use seisfe_registry::{BuildContext, ElementNodes, Integration, Transf};

impl BuildContext for Session {
    fn ndm(&mut self, command: &str) -> Result<usize, CliError> {
        Ok(self.domain(command)?.ndm())
    }
    fn note(&mut self, message: String) {
        Session::note(self, message);
    }

    fn material(&mut self, tag: u32, command: &str) -> Result<Box<dyn UniaxialMaterial>, CliError> {
        material_by_tag(self, tag, command)
    }

    fn section(&mut self, tag: u32, command: &str) -> Result<Box<dyn Section>, CliError> {
        section_by_tag(self, tag, command)
    }

    fn transf(&self, tag: u32) -> Option<Transf> {
        self.transfs.get(&tag).copied()
    }

    fn integration(&self, tag: u32) -> Option<Integration> {
        self.integrations.get(&tag).cloned()
    }

    fn element_nodes(
        &mut self,
        element: u32,
        nodes: &[u32],
        command: &str,
    ) -> Result<ElementNodes, CliError> {
        let d = self.domain(command)?;
        let tags: Vec<NodeTag> = nodes.iter().map(|&t| NodeTag(t)).collect();
        let (idx, coords) =
            d.element_nodes(EleTag(element), &tags)
                .map_err(|source| CliError::Model {
                    command: command.to_string(),
                    source,
                })?;
        let ndf = idx.first().map(|&i| d.node(i).ndf).unwrap_or(d.ndf());
        Ok(ElementNodes {
            idx,
            coords: coords.iter().map(|c| c.to_vec()).collect(),
            ndm: d.ndm(),
            ndf,
        })
    }
}
